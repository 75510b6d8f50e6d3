#!/usr/bin/env bash
# README command 1: installs what is missing, builds the command-line program ridge_valley_3 and runs
# the whole pipeline (curvature, ridge/valley points, feature lines, augmented cloud, enhancement,
# pictures) on the two built-in inputs, writing everything to out/:
#  - the paper's synthetic surface z = 2 sin x (1 + y/10) (no normals: estimated), conformal mode;
#  - a blurred CAD part: CGAL's fandisk mesh (Debian's libcgal-demo) sampled with 30000 points and
#    its sharp edges rounded over 3 spacings, restored by sharp feature recovery.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
bash "$top/scripts/install_dependencies.sh"
bash "$top/scripts/configure.sh" -DRIDGE_VALLEY_3_BUILD_TOOLS=ON
cmake --build "$top/build" --target rv3_tool -j "$(nproc)"
tool="$top/build/tools/Ridge_valley_3/ridge_valley_3"
out="$top/out"
mkdir -p "$out"

echo "== 1. the paper's sine surface (section 3, Fig. 5): conformal enhancement by 3 rho"
"$tool" all "$top/examples/Ridge_valley_3/data/sine_surface.xyz" -o "$out/sine_surface" --render --view=-110,50

echo
echo "== 2. a blurred CAD part (fandisk): sampled, edges rounded, then sharp feature recovery"
"$tool" sample "$top/data/cgal/fandisk.off" -o "$out/fandisk" --points 30000 --blur 3
"$tool" all "$out/fandisk/fandisk_blurred.ply" -o "$out/fandisk" --mode sharp --render

echo
echo "Pictures (PNG): $out/sine_surface/ and $out/fandisk/"
echo "  *_mean_curvature.png  the cloud coloured by MLS mean curvature (red convex, blue concave)"
echo "  *_epd.png             the extreme-point-distance heat map (bright: a curvature peak within reach)"
echo "  *_lines.png           the feature lines over the cloud (red ridges, blue valleys)"
echo "  *_before_after.png    the cloud before and after enhancement, same view, shaded by the normals"
echo "Point clouds (PLY, for MeshLab / CloudCompare), lines (CGAL polylines and PLY) and *_summary.json beside them."
