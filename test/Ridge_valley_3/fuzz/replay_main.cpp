// A main() for the libFuzzer targets of this folder without libFuzzer: feeds each file named on the
// command line (a folder: each file in it, in name order) once to LLVMFuzzerTestOneInput. Built with
// the sanitizers by the test command (test/Ridge_valley_3/CMakeLists.txt, RIDGE_VALLEY_3_SANITIZE), it
// replays the kept regression inputs and the seed corpus with g++, so that the bugs fixed before stay
// fixed without clang; the fuzzing itself is scripts/run_fuzzers.sh. A target reports a finding by
// aborting, which fails the test.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::filesystem::path> inputs_of(const std::filesystem::path& path)
{
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(path)) {
    for (const auto& entry : std::filesystem::directory_iterator(path))
      if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  return files;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE_OR_FOLDER...\n", argv[0]);
    return 2;
  }
  std::size_t replayed = 0;
  for (int a = 1; a < argc; ++a) {
    if (!std::filesystem::exists(argv[a])) {
      std::fprintf(stderr, "%s: no such file or folder: %s\n", argv[0], argv[a]);
      return 2;
    }
    for (const std::filesystem::path& file : inputs_of(argv[a])) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (!in.eof() && in.fail()) {
        std::fprintf(stderr, "%s: cannot read %s\n", argv[0], file.c_str());
        return 2;
      }
      std::printf("replaying %s (%zu bytes)\n", file.c_str(), bytes.size());
      std::fflush(stdout);  // a crash below still shows which input it was
      // an empty file is an empty input, as libFuzzer passes it (data is then not dereferenced)
      static const std::uint8_t empty = 0;
      LLVMFuzzerTestOneInput(bytes.empty() ? &empty : reinterpret_cast<const std::uint8_t*>(bytes.data()),
                             bytes.size());
      ++replayed;
    }
  }
  std::printf("%zu input(s) replayed without a finding\n", replayed);
  return replayed > 0 ? 0 : 1;
}
