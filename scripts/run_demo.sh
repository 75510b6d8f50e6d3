#!/usr/bin/env bash
# README command 1: installs what is missing, builds the example program and runs the package's
# main job on the built-in default input (the paper's sine surface), writing results to out/:
# curvature, ridge/valley points, feature lines, augmented cloud, enhanced cloud.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
bash "$top/scripts/install_dependencies.sh"
bash "$top/scripts/configure.sh" -DRIDGE_VALLEY_3_BUILD_EXAMPLES=ON
cmake --build "$top/build" --target estimate_mls_curvature_example detect_ridge_valley_points_example \
  enhance_features_example -j "$(nproc)"
mkdir -p "$top/out"
input="$top/examples/Ridge_valley_3/data/sine_surface.xyz"
echo "== curvature (equations (1)-(2)) of $input"
"$top/build/examples/Ridge_valley_3/estimate_mls_curvature_example" "$input" "$top/out/sine_surface_curvature.ply"
echo "== ridge/valley points (EPD criterion) and feature lines"
"$top/build/examples/Ridge_valley_3/detect_ridge_valley_points_example" "$input" \
  "$top/out/sine_surface_features.ply" "$top/out/sine_surface_lines.polylines.txt" \
  "$top/out/sine_surface_augmented.ply"
echo "== conformal enhancement of the feature lines (objective (7), amplitude 3 rho)"
"$top/build/examples/Ridge_valley_3/enhance_features_example" "$input" "$top/out/sine_surface_enhanced.ply"
echo "Results in out/: sine_surface_curvature.ply (scalar fields mean_curvature, gaussian_curvature),"
echo "sine_surface_features.ply (feature_type +1 ridge / -1 valley), sine_surface_lines.polylines.txt,"
echo "sine_surface_augmented.ply (input + feature points; feature_type 0 input, +1 ridge, -1 valley),"
echo "sine_surface_enhanced.ply (the cloud with its ridge raised and its valley deepened, new normals)."
