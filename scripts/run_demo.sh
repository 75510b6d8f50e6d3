#!/usr/bin/env bash
# README command 1: installs what is missing, builds the example program and runs the package's
# main job on the built-in default input (the paper's sine surface), writing results to out/.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
bash "$top/scripts/install_dependencies.sh"
bash "$top/scripts/configure.sh" -DRIDGE_VALLEY_3_BUILD_EXAMPLES=ON
cmake --build "$top/build" --target estimate_mls_curvature_example -j "$(nproc)"
mkdir -p "$top/out"
"$top/build/examples/Ridge_valley_3/estimate_mls_curvature_example" \
  "$top/examples/Ridge_valley_3/data/sine_surface.xyz" "$top/out/sine_surface_curvature.ply"
echo "Open out/sine_surface_curvature.ply in MeshLab or CloudCompare (scalar field: mean_curvature)."
