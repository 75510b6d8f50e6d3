# The command-line program ridge_valley_3: every step and the whole pipeline on files, with pictures.
find_package(PNG REQUIRED)
