#!/usr/bin/env bash
# Rebuilds the paper's experiments of section 6 (Fig. 5, 8, 9, 10, 11/13/14, 12, 15) from nothing but the
# sources and CGAL's data set: the pictures doc/Ridge_valley_3/fig/paper_*.png of the manual's section
# "The Paper's Experiments", and one Markdown table per figure in OUT (printed at the end as well).
#
#   benchmarks/Ridge_valley_3/Paper/make_paper_figures.sh
#   BUILD_DIR=... (default build), OUT=... (default BUILD_DIR/paper_figures), JOBS=... (default 1),
#   NO_BUILD=1 to use the binaries as they are.
#
# Programs: the command-line program ridge_valley_3 (every detection, line and enhancement run that it can
# do), paper_figure_data (analytic surfaces, measures against their truth, pictures of point subsets),
# paper_node_normals (Fig. 10: the library's lines with noisy node normals) and bench_enhancement_quality
# (Fig. 11/13/14: the package against CGAL's bilateral_smooth_point_set and edge_aware_upsample_point_set).
# Needs cmake, a C++17 compiler, CGAL 5.5, Eigen, libpng, jq; no Python. On 2 cores: about 6 minutes to compile
# the four programs (-j1), then about 3 minutes to run.
set -euo pipefail
top="$(cd "$(dirname "$0")/../../.." && pwd)"
build="${BUILD_DIR:-$top/build}"
out="${OUT:-$build/paper_figures}"
fig="$top/doc/Ridge_valley_3/fig"
work="$out/work"
tool="$build/tools/Ridge_valley_3/ridge_valley_3"
data="$build/benchmarks/Ridge_valley_3/paper_figure_data"
nodes="$build/benchmarks/Ridge_valley_3/paper_node_normals"
bench="$build/benchmarks/Ridge_valley_3/bench_enhancement_quality"
command -v jq >/dev/null || { echo "make_paper_figures.sh: jq is needed (apt-get install jq)" >&2; exit 1; }

bash "$top/scripts/fetch_cgal_data.sh" >/dev/null
if [ -z "${NO_BUILD:-}" ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    launcher=()
    command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRIDGE_VALLEY_3_BUILD_BENCHMARKS=ON \
      -DRIDGE_VALLEY_3_BUILD_TOOLS=ON -DRIDGE_VALLEY_3_BUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF "${launcher[@]}" >/dev/null
  fi
  cmake --build "$build" -j "${JOBS:-1}" --target rv3_tool paper_figure_data paper_node_normals bench_enhancement_quality >/dev/null
fi
mkdir -p "$out" "$work" "$fig"
commit="$(git -C "$top" rev-parse --short HEAD 2>/dev/null || echo '?')"
git -C "$top" diff --quiet -- include tools benchmarks 2>/dev/null || commit="$commit + uncommitted changes"
stamp="commit $commit, \`benchmarks/Ridge_valley_3/Paper/make_paper_figures.sh\`"

# value of KEY in a file of "key value" lines (paper_figure_data's and paper_node_normals' output)
kv() { awk -v k="$2" '$1 == k { print $2 }' "$1"; }
# the average spacing rho that the program measured (its summary)
rho_of() { jq -r .parameters.average_spacing "$1"; }
# x / y with a fixed number of decimals
ratio() { awk -v a="$1" -v b="$2" -v d="${3:-2}" 'BEGIN { printf "%.*f", d, a / b }'; }
# the range of the z coordinates of an ASCII PLY in rho
z_range() { awk -v r="$2" '/end_header/ { h = 1; next } h { if (n++ == 0 || $3 < lo) lo = $3; if (n == 1 || $3 > hi) hi = $3 } END { printf "%.2f", (hi - lo) / r }' "$1"; }
R="--render --ascii --quiet"
P="$work/panel"   # prefix of the intermediate single pictures
mkdir -p "$P"

# ------------------------------------------------------------------------------------------------
# Fig. 5: multiscale feature points on z = 2 sin x (1 + y/10), threshold against the EPD criterion
sine="$top/examples/Ridge_valley_3/data/sine_surface.xyz"
lines5="1.5707963268:r,4.7123889804:v"   # the ridge x = pi/2 and the valley x = 3 pi/2
view5=(--view=-110,50)
"$tool" all "$sine" -o "$work/fig5" --criterion paper $R "${view5[@]}" --image-size 400x300
"$tool" detect "$sine" -o "$work/fig5_default" --ascii --quiet
rho5="$(rho_of "$work/fig5/sine_surface_summary.json")"
"$data" band "$work/fig5/sine_surface_points.ply" --lines "$lines5" --spacing "$rho5" --png "$P/fig5_band.png" \
  "${view5[@]}" --size 400x300 > "$work/fig5_band.txt"
"$data" overlay "$work/fig5/sine_surface_points.ply" "$work/fig5/sine_surface_features.ply" "$P/fig5_points.png" \
  --spacing "$rho5" "${view5[@]}" --size 400x300
"$data" score "$work/fig5/sine_surface_features.ply" --lines "$lines5" --spacing "$rho5" --y-range 0,3.14159265 > "$work/fig5_paper.txt"
"$data" score "$work/fig5_default/sine_surface_features.ply" --lines "$lines5" --spacing "$rho5" --y-range 0,3.14159265 > "$work/fig5_default.txt"
"$data" join "$work/fig5/sine_surface_mean_curvature.png" "$P/fig5_band.png" "$work/fig5/sine_surface_epd.png" "$P/fig5_points.png" \
  "$fig/paper_fig5.png"
b="$work/fig5_band.txt"
{
  echo "Fig. 5, $(kv "$b" points) points, ρ = $(printf %.4f "$rho5"); true lines x = π/2 (ridge), 3π/2 (valley). $stamp"
  echo
  echo "| selection | points | within ρ of a true line | farther | RMS distance to the line (ρ) | line length covered |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: |"
  for lvl in low mid; do
    name="mean curvature magnitude ≥ $(printf %.3f "$(kv "$b" threshold_$lvl)") (the $([ $lvl = low ] && echo "weakest (5th percentile)" || echo "median") on the lines)"
    echo "| $name | $(kv "$b" above_$lvl) | $(kv "$b" near_$lvl) | $(( $(kv "$b" above_$lvl) - $(kv "$b" near_$lvl) )) (up to $(kv "$b" band_halfwidth_${lvl}_rho) ρ) | – | $(kv "$b" coverage_$lvl) |"
  done
  for c in paper default; do
    s="$work/fig5_$c.txt"
    echo "| EPD points, \`--criterion $c\` | $(kv "$s" features) | $(kv "$s" on_line) | $(( $(kv "$s" off_line) + $(kv "$s" wrong_type) )) | $(kv "$s" rms_offset_rho) | $(kv "$s" coverage) |"
  done
  echo
  echo "Lines from the \`--criterion paper\` points: the significance rule keeps $(jq .lines.significance.kept "$work/fig5/sine_surface_summary.json") of $(jq .lines.significance.dropped "$work/fig5/sine_surface_summary.json" | awk -v k="$(jq .lines.significance.kept "$work/fig5/sine_surface_summary.json")" '{ print $1 + k }')."
} > "$out/fig5.md"

# ------------------------------------------------------------------------------------------------
# Fig. 8: close ridges z = A sin(B x) (period 8 spacings), EPD neighbours with and without screening
lines8="$("$data" surface ridges "$work/ridges.xyz" --spacing 0.02 --period 8 | awk '$1 == "lines" { print $2 }')"
view8=(--view=-60,50)
: > "$work/fig8_rows.txt"
for radius in 3rho 6rho; do
  for scr in on off; do
    extra=(); [ $scr = off ] && extra=(--no-screening)
    d="$work/fig8_${radius}_$scr"
    "$tool" lines "$work/ridges.xyz" -o "$d" --name ridges --criterion paper --radius $radius "${extra[@]}" --ascii --quiet
    r8="$(rho_of "$d/ridges_summary.json")"
    "$data" score "$d/ridges_features.ply" --lines "$lines8" --spacing "$r8" --y-range 0,1.2 > "$d/score.txt"
    echo "| $radius | $scr | $(kv "$d/score.txt" features) | $(kv "$d/score.txt" on_line) | $(kv "$d/score.txt" wrong_type) | $(kv "$d/score.txt" off_line) | $(kv "$d/score.txt" rms_offset_rho) | $(kv "$d/score.txt" coverage) | $(jq .lines.lines "$d/ridges_summary.json") |" >> "$work/fig8_rows.txt"
  done
done
"$tool" enhance "$work/ridges.xyz" -o "$work/fig8_sharp" --name ridges --criterion paper --radius 6rho --mode sharp \
  --amplitude 3rho $R "${view8[@]}" --image-size 400x300
r8="$(rho_of "$work/fig8_sharp/ridges_summary.json")"
for scr in off on; do
  "$data" overlay "$work/fig8_6rho_$scr/ridges_points.ply" "$work/fig8_6rho_$scr/ridges_features.ply" "$P/fig8_$scr.png" \
    --spacing "$r8" "${view8[@]}" --size 400x300
done
"$data" slide "$work/fig8_sharp/ridges_augmented.ply" "$work/fig8_sharp/ridges_enhanced.ply" --spacing "$r8" --near-x 0 \
  --png "$P/fig8_sharp.png" "${view8[@]}" --size 400x300 > /dev/null
"$data" join "$work/fig8_sharp/ridges_mean_curvature.png" "$P/fig8_off.png" "$P/fig8_on.png" "$P/fig8_sharp.png" "$fig/paper_fig8.png"
s8="$work/fig8_sharp/ridges_summary.json"
{
  echo "Fig. 8, z = 1.5s sin(2π x / 8s), s = 0.02, $(jq .input.points "$s8") points, ρ = $(printf %.4f "$r8"): ridges and valleys 4s = $(ratio 0.08 "$r8") ρ apart; \`--criterion paper\`. $stamp"
  echo
  echo "| radius r | screening | feature points | on the right line (within ρ) | on a line of the other type | off every line | RMS offset (ρ) | line length covered | lines |"
  echo "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
  cat "$work/fig8_rows.txt"
  echo
  echo "Sharpening (\`--mode sharp --amplitude 3rho\`, r = 6ρ, screening on): $(jq .lines.lines "$s8") lines, $(jq .lines.nodes "$s8") nodes, $(jq .enhancement.enhanced_points "$s8") points enhanced; height range (max z − min z) $(z_range "$work/fig8_sharp/ridges_augmented.ply" "$r8") ρ before, $(z_range "$work/fig8_sharp/ridges_enhanced.ply" "$r8") ρ after."
} > "$out/fig8.md"

# ------------------------------------------------------------------------------------------------
# Fig. 9: an asymmetric crest, the three modes, z-only against free 3D
"$data" surface sqrt "$work/sqrt.xyz" > /dev/null
"$tool" detect "$work/sqrt.xyz" -o "$work/fig9_sqrt" --name sqrt --ascii --quiet
"$tool" detect "$work/sqrt.xyz" -o "$work/fig9_sqrt_paper" --name sqrt --criterion paper --ascii --quiet
median_x() { awk '/end_header/ { h = 1; next } h { print $1 }' "$1" | sort -g | awk '{ v[NR] = $1 } END { if (NR) printf "%.2f", v[int((NR + 1) / 2)]; else printf "–" }'; }
"$data" surface crest "$work/crest.xyz" > /dev/null
crest_x=1.2
: > "$work/fig9_rows.txt"
for mode in conformal sharp cad; do
  for param in z free; do
    extra=(); [ $param = free ] && extra=(--free-3d)
    d="$work/fig9_${mode}_$param"
    "$tool" enhance "$work/crest.xyz" -o "$d" --name crest --mode $mode "${extra[@]}" --ascii --quiet
    r9="$(rho_of "$d/crest_summary.json")"
    "$data" slide "$d/crest_augmented.ply" "$d/crest_enhanced.ply" --spacing "$r9" --near-x $crest_x > "$d/slide.txt"
    echo "| $mode | $([ $param = z ] && echo z-only || echo free 3D) | $(ratio "$(jq .enhancement.mean_amplitude "$d/crest_summary.json")" "$r9") | $(kv "$d/slide.txt" moved) | $(kv "$d/slide.txt" max_lateral_rho) | $(kv "$d/slide.txt" rms_lateral_rho) | $(kv "$d/slide.txt" max_vertical_rho) | $(kv "$d/slide.txt" hole_before_rho) | $(kv "$d/slide.txt" hole_after_rho) |" >> "$work/fig9_rows.txt"
  done
done
r9="$(rho_of "$work/fig9_conformal_z/crest_summary.json")"
box9=(--box 0.6,1.8,0,1.5)
"$data" slide "$work/fig9_conformal_z/crest_augmented.ply" "$work/fig9_conformal_z/crest_augmented.ply" --spacing "$r9" \
  --near-x $crest_x --png "$P/fig9_input.png" --view=-90,20 --size 400x300 "${box9[@]}" > /dev/null
for mode in conformal sharp cad; do
  "$data" slide "$work/fig9_${mode}_z/crest_augmented.ply" "$work/fig9_${mode}_z/crest_enhanced.ply" --spacing "$r9" \
    --near-x $crest_x --png "$P/fig9_$mode.png" --view=-90,20 --size 400x300 "${box9[@]}" > /dev/null
done
"$data" join "$P/fig9_input.png" "$P/fig9_conformal.png" "$P/fig9_sharp.png" "$P/fig9_cad.png" "$fig/paper_fig9_modes.png"
for param in z free; do
  "$data" slide "$work/fig9_conformal_$param/crest_augmented.ply" "$work/fig9_conformal_$param/crest_enhanced.ply" \
    --spacing "$r9" --near-x $crest_x --png "$P/fig9_top_$param.png" --view=0,90 --size 300x300 --box 0.85,1.55,0.4,1.1 \
    --fill 0 > /dev/null
done
"$data" join "$P/fig9_top_z.png" "$P/fig9_top_free.png" "$fig/paper_fig9_sliding.png"
{
  echo "Fig. 9, the asymmetric crest z = (x − 1.2)/2 − 0.1 ln cosh((x − 1.2)/0.1) (slopes 1.5 and −0.5) on [0, 3] × [0, 1.5], $(jq .input.points "$work/fig9_conformal_z/crest_summary.json") points, ρ = $(printf %.4f "$r9"), $(jq .lines.lines "$work/fig9_conformal_z/crest_summary.json") line at x = 1.2; default amplitudes. Holes: the largest distance, seen from above, from a point of the strip |x − 1.2| < 3ρ to the nearest point of the cloud. $stamp"
  echo
  echo "| mode | parameterization | mean amplitude (ρ) | points moved | largest lateral move (ρ) | RMS lateral move (ρ) | largest move along z (ρ) | largest hole before (ρ) | after (ρ) |"
  echo "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
  cat "$work/fig9_rows.txt"
  echo
  echo "The paper's own surface z = sin √x on [0.5, 7] × [0, 2] ($(jq .input.points "$work/fig9_sqrt/sqrt_summary.json") points): $(jq .detection.feature_points "$work/fig9_sqrt/sqrt_summary.json") feature points with the default criterion; $(jq .detection.feature_points "$work/fig9_sqrt_paper/sqrt_summary.json") with \`--criterion paper\`, median x = $(median_x "$work/fig9_sqrt_paper/sqrt_features.ply") (the crest is at x = π²/4 = 2.47)."
} > "$out/fig9.md"

# ------------------------------------------------------------------------------------------------
# Fig. 10: rotation optimisation against noisy node normals, on a wavy ridge
"$data" surface strip "$work/strip.xyz" > /dev/null
: > "$work/fig10_rows.txt"
for angle in 10 20; do
  d="$work/fig10_$angle"
  mkdir -p "$d"
  "$nodes" "$work/strip.xyz" "$d" --angle $angle > "$d/run.txt"
  r10="$(kv "$d/run.txt" spacing)"
  for rot in off on; do
    "$data" fold "$d/augmented.ply" "$d/rotation_$rot.ply" --spacing "$r10" > "$d/fold_$rot.txt"
    echo "| ±$angle° | $rot | $(kv "$d/run.txt" rotation_${rot}_rms_to_reference_rho) | $(kv "$d/run.txt" rotation_${rot}_max_to_reference_rho) | $(kv "$d/fold_$rot.txt" fold_p99_after_deg) | $(kv "$d/fold_$rot.txt" fold_max_after_deg) |" >> "$work/fig10_rows.txt"
  done
done
d="$work/fig10_20"
"$data" fold "$d/augmented.ply" "$d/reference.ply" --spacing "$r10" > "$d/fold_reference.txt"
for rot in off on; do
  "$data" deviation "$d/reference.ply" "$d/rotation_$rot.ply" "$P/fig10_$rot.png" --spacing "$r10" --range 0.5 \
    --view=-60,45 --size 400x300
done
"$data" slide "$d/augmented.ply" "$d/reference.ply" --spacing "$r10" --near-x 0 --png "$P/fig10_reference.png" \
  --view=-60,45 --size 400x300 > /dev/null
"$data" join "$P/fig10_reference.png" "$P/fig10_off.png" "$P/fig10_on.png" "$fig/paper_fig10.png"
{
  echo "Fig. 10, the wavy ridge z = 0.4 exp(−(y − 0.5 sin x)² / (2 · 0.35²)) on [0, 2π] × [−1.8, 1.8], $(kv "$d/run.txt" points) points, ρ = $(printf %.4f "$r10"), $(kv "$d/run.txt" lines) lines, $(kv "$d/run.txt" nodes) nodes; conformal enhancement of 3ρ; each node normal turned about the node tangent by a random angle in [−A, A] (\`paper_node_normals\`). Distances to the enhancement with the exact node normals (the reference), over the $(kv "$d/run.txt" rotation_on_moved) points that move. Normal jump: the largest angle between the PCA normal (12 neighbours) of a moved point and those of its 6 nearest neighbours; $(kv "$d/fold_reference.txt" fold_p99_after_deg)° (99th percentile) and $(kv "$d/fold_reference.txt" fold_max_after_deg)° (largest) on the reference, $(kv "$d/fold_reference.txt" fold_p99_before_deg)° and $(kv "$d/fold_reference.txt" fold_max_before_deg)° on the input. $stamp"
  echo
  echo "| node normal error A | rotation optimisation | RMS distance to the reference (ρ) | largest (ρ) | normal jump, 99th percentile (°) | largest (°) |"
  echo "| --- | --- | ---: | ---: | ---: | ---: |"
  cat "$work/fig10_rows.txt"
} > "$out/fig10.md"

# ------------------------------------------------------------------------------------------------
# Fig. 11/13/14: fandisk, clean and noisy, CAD and sharp recovery against CGAL's edge-aware methods
mkdir -p "$work/fig11_clouds"
RV3_BENCH_DUMP="$work/fig11_clouds" "$bench" --inputs fandisk --noise clean,0.1,0.3 \
  --methods input,sharpen,cad,bilateral,upsample --threads "${JOBS:-1}" > "$work/fig11_bench.txt"
fandisk="$top/data/cgal/fandisk.off"
"$tool" sample "$fandisk" -o "$work/fig11" --points 80000 --blur 3 --quiet
"$tool" sample "$fandisk" -o "$work/fig11" --name fandisk_noisy --points 80000 --blur 3 --noise 0.3 --quiet
"$tool" all "$work/fig11/fandisk_blurred.ply" -o "$work/fig11" --name clean_cad --mode cad $R --image-size 400x400
"$tool" all "$work/fig11/fandisk_noisy_noisy.ply" -o "$work/fig11" --name noisy_cad --mode cad $R --image-size 400x400
cp "$work/fig11/clean_cad_before_after.png" "$fig/paper_fig11_clean_cad.png"
cp "$work/fig11/noisy_cad_before_after.png" "$fig/paper_fig13_noisy_cad.png"
# the benchmark's own outputs side by side (input, bilateral x3, edge-aware upsampling, CAD), clean and 0.3 rho
printf 'ply\nformat ascii 1.0\nelement vertex 0\nproperty double x\nproperty double y\nproperty double z\nend_header\n' \
  > "$work/fig11_clouds/no_marks.ply"
rho11=$(jq .sample.spacing "$work/fig11/fandisk_summary.json")
for noise in clean 0.3rho; do
  panels=()
  for m in input bilateral_x3 edge_aware_upsample cad; do
    "$data" overlay "$work/fig11_clouds/fandisk_${noise}_$m.ply" "$work/fig11_clouds/no_marks.ply" \
      "$P/fig11_${noise}_$m.png" --view 30,35 --size 400x400 --spacing "$rho11"
    panels+=("$P/fig11_${noise}_$m.png")
  done
  "$data" join "${panels[@]}" "$P/fig11_${noise}_methods.png"
done
cp "$P/fig11_clean_methods.png" "$fig/paper_fig11_methods.png"
cp "$P/fig11_0.3rho_methods.png" "$fig/paper_fig13_methods.png"
{
  echo "Fig. 11/13/14, CGAL's fandisk sampled (80000 points, blue noise) and blurred over 3ρ as \`ridge_valley_3 sample --points 80000 --blur 3\` does (\`rv3_samples::sample_blurred_mesh()\`), clean and with Gaussian noise of 0.1ρ and 0.3ρ per coordinate (normals re-estimated); the package's defaults (automatic amplitude) against CGAL's \`bilateral_smooth_point_set\` (k = 18, sharpness 25°, 1/3/5 iterations) and \`edge_aware_upsample_point_set\` (sharpness 25°, 2 × points). Distances to the mesh in ρ; band: output points within 3ρ of a sharp edge of the mesh (dihedral angle > 30°); coverage: fraction of the sharp-edge length with an output point within 0.5ρ. $stamp (\`bench_enhancement_quality --inputs fandisk --noise clean,0.1,0.3 --methods input,sharpen,cad,bilateral,upsample\`)"
  echo
  grep '^|' "$work/fig11_bench.txt"
  echo
  echo "Pictures: \`ridge_valley_3 all ... --mode cad\` on the clean cloud ($(jq .lines.lines "$work/fig11/clean_cad_summary.json") lines) and on the cloud with noise of 0.3ρ (\`sample --noise 0.3\`: normals dropped and re-estimated; $(jq .lines.lines "$work/fig11/noisy_cad_summary.json") lines); the benchmark's outputs (input, bilateral ×3, EAR, CAD) side by side, clean and 0.3ρ: paper_fig11_methods.png, paper_fig13_methods.png."
} > "$out/fig11.md"

# ------------------------------------------------------------------------------------------------
# Fig. 12: armadillo, sharp and conformal enhancement with adaptive regions
arma="$top/data/cgal/armadillo.off"
: > "$work/fig12_rows.txt"
for mode in sharp conformal; do
  "$tool" all "$arma" -o "$work/fig12" --name arma_$mode --mode $mode --adaptive $R --view=90,0 --image-size 400x400
  s="$work/fig12/arma_${mode}_summary.json"
  r12="$(rho_of "$s")"
  "$data" slide "$work/fig12/arma_${mode}_augmented.ply" "$work/fig12/arma_${mode}_enhanced.ply" --spacing "$r12" \
    --near-x 0 > "$work/fig12/move_$mode.txt"
  m="$work/fig12/move_$mode.txt"
  echo "| $mode | $(jq .lines.lines "$s") | $(jq .lines.nodes "$s") | $(ratio "$(jq .enhancement.mean_amplitude "$s")" "$r12") | $(jq .enhancement.enhanced_points "$s") | $(jq .enhancement.maintained_points "$s") | $(kv "$m" moved) | $(kv "$m" rms_move_rho) | $(kv "$m" max_move_rho) |" >> "$work/fig12_rows.txt"
done
"$data" join "$work/fig12/arma_sharp_before_after.png" "$work/fig12/arma_conformal_before_after.png" "$fig/paper_fig12.png"
{
  echo "Fig. 12, CGAL's armadillo.off (its $(jq .input.points "$work/fig12/arma_sharp_summary.json") vertices as the cloud, ρ = $(printf %.4g "$r12")), \`--adaptive\` (amplitude and regions per node from its affiliated points). $stamp"
  echo
  echo "| mode | lines | nodes | mean amplitude (ρ) | points enhanced | points maintained | points moved | RMS move (ρ) | largest move (ρ) |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
  cat "$work/fig12_rows.txt"
} > "$out/fig12.md"

# ------------------------------------------------------------------------------------------------
# Fig. 15: a non-uniform scan-line cloud of fandisk, lines and CAD enhancement
"$tool" sample "$fandisk" -o "$work/fig15" --name scans --sampling scans --scan-gap 3 --points 40000 --blur 3 --quiet
"$tool" all "$work/fig15/scans_blurred.ply" -o "$work/fig15" --name scans --mode cad $R --image-size 400x400
"$tool" all "$work/fig11/fandisk_blurred.ply" -o "$work/fig15" --name even --mode cad --ascii --quiet --outputs lines
"$data" join "$work/fig15/scans_lines.png" "$work/fig15/scans_before_after.png" "$fig/paper_fig15.png"
{
  echo "Fig. 15, CGAL's fandisk as parallel scan lines 3 spacings apart (\`sample --sampling scans --scan-gap 3 --points 40000 --blur 3\`), against the even sample of Fig. 11 (same blur); \`--mode cad\`. $stamp"
  echo
  echo "| cloud | points | ρ | feature points | lines | nodes | total line length | points enhanced |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
  for n in scans even; do
    s="$work/fig15/${n}_summary.json"
    echo "| $n | $(jq .input.points "$s") | $(printf %.4g "$(rho_of "$s")") | $(jq .detection.feature_points "$s") | $(jq .lines.lines "$s") | $(jq .lines.nodes "$s") | $(printf %.3f "$(jq .lines.total_length "$s")") | $(jq .enhancement.enhanced_points "$s") |"
  done
} > "$out/fig15.md"

for f in 5 8 9 10 11 12 15; do
  echo "### Fig. $f"
  echo
  cat "$out/fig$f.md"
  echo
done | tee "$out/paper_figures.md"
ls -la "$fig"/paper_*.png >&2
