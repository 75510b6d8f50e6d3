#!/usr/bin/env bash
# Regenerates the manual's figures (doc/Ridge_valley_3/fig/*.png) with the command-line program's
# renderer: the two inputs of README command 1, and fandisk as the detection benchmark samples it
# (20000 points at random by area, and as scan lines 2.5 spacings apart, both blurred by a Gaussian of
# sigma = 2 spacings: --blur 4), and CGAL's kitten scan and armadillo (the significance rule's lines, the enhancement of the kept ones). Run after `bash scripts/run_demo.sh` (which builds the program and
# fetches CGAL's data).
set -euo pipefail
top="$(cd "$(dirname "$0")/../.." && pwd)"
tool="${RV3_TOOL:-$top/build/tools/Ridge_valley_3/ridge_valley_3}"
fig="$top/doc/Ridge_valley_3/fig"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$tool" all "$top/examples/Ridge_valley_3/data/sine_surface.xyz" -o "$work/sine" --render --quiet \
  --view=-110,50 --image-size 560x420
"$tool" sample "$top/data/cgal/fandisk.off" -o "$work/fandisk" --points 30000 --blur 3 --quiet
"$tool" all "$work/fandisk/fandisk_blurred.ply" -o "$work/fandisk" --mode sharp --render --quiet --image-size 480x480
"$tool" sample "$top/data/cgal/fandisk.off" -o "$work/random" --name fandisk_random --sampling random \
  --points 20000 --blur 4 --quiet
"$tool" all "$work/random/fandisk_random_blurred.ply" -o "$work/random" --mode cad --render --quiet --image-size 480x480
"$tool" sample "$top/data/cgal/fandisk.off" -o "$work/scans" --name fandisk_scans --sampling scans --scan-gap 2.5 \
  --points 20000 --blur 4 --quiet
"$tool" lines "$work/scans/fandisk_scans_blurred.ply" -o "$work/scans" --render --quiet --image-size 480x480
"$tool" all "$top/data/cgal/kitten.xyz" -o "$work/kitten" --render --quiet --view=0,80 --image-size 480x480
"$tool" all "$top/data/cgal/armadillo.off" -o "$work/armadillo" --render --quiet --view=90,0 --image-size 420x420
"$tool" all "$top/data/cgal/armadillo.off" -o "$work/armadillo" --name armadillo_adaptive --adaptive --render --quiet \
  --view=90,0 --image-size 420x420
cp "$work/sine/sine_surface_mean_curvature.png" "$fig/sine_mean_curvature.png"
cp "$work/sine/sine_surface_epd.png" "$fig/sine_epd.png"
cp "$work/sine/sine_surface_lines.png" "$fig/sine_lines.png"
cp "$work/sine/sine_surface_before_after.png" "$fig/sine_before_after.png"
cp "$work/fandisk/fandisk_blurred_lines.png" "$fig/fandisk_lines.png"
cp "$work/fandisk/fandisk_blurred_before_after.png" "$fig/fandisk_before_after.png"
cp "$work/random/fandisk_random_blurred_lines.png" "$fig/fandisk_random_lines.png"
cp "$work/random/fandisk_random_blurred_before_after.png" "$fig/fandisk_random_before_after.png"
cp "$work/scans/fandisk_scans_blurred_lines.png" "$fig/fandisk_scans_lines.png"
cp "$work/kitten/kitten_lines.png" "$fig/kitten_lines.png"
cp "$work/kitten/kitten_before_after.png" "$fig/kitten_before_after.png"
cp "$work/armadillo/armadillo_before_after.png" "$fig/armadillo_before_after.png"
cp "$work/armadillo/armadillo_adaptive_before_after.png" "$fig/armadillo_adaptive_before_after.png"
ls -la "$fig"
