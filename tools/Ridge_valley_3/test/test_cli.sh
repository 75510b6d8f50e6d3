#!/usr/bin/env bash
# The command-line program on good and bad input: exit codes, one-line errors naming the problem,
# no partial output left behind, the input never overwritten, and the expected outputs of a run.
# Usage: test_cli.sh PATH_TO_ridge_valley_3 SINE_SURFACE.xyz WORK_DIR
set -uo pipefail
tool="$1"; sine="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0

# expect CODE PATTERN ARGS...: exit code CODE, and stderr's first line matching PATTERN
expect() {
  local code="$1" pattern="$2"; shift 2
  "$tool" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  local first; first="$(grep -m1 '^ridge_valley_3: error' "$work/stderr" || true)"
  local errors; errors="$(grep -c 'rror' "$work/stderr")"
  if [ "$errors" -gt 1 ]; then
    echo "FAIL: ridge_valley_3 $* -> more than one error line: $(cat "$work/stderr")"; failures=$((failures + 1))
  fi
  if [ "$rc" -ne "$code" ] || ! grep -qE -- "$pattern" <<< "$first"; then
    echo "FAIL: ridge_valley_3 $* -> exit $rc (expected $code), stderr: '$first' (expected /$pattern/)"
    failures=$((failures + 1))
  fi
  if [ "$rc" -gt 128 ]; then echo "FAIL: crashed (signal $((rc - 128))) on: $*"; failures=$((failures + 1)); fi
}
# no_partial DIR: no temporary file left behind
no_partial() {
  if ls -a "$1" 2>/dev/null | grep -q '\.partial'; then
    echo "FAIL: a temporary .partial file was left in $1"; failures=$((failures + 1))
  fi
}

# --- command line
expect 0 '^$' --help
expect 2 'missing STEP' 
expect 2 'missing INPUT' all
expect 2 "unknown step 'smooth'" smooth "$sine"
expect 2 'expected default or paper' detect "$sine" --criterion thesis
expect 2 'expected slope or mls' curvature "$sine" --curvature-estimator jet
expect 2 "unknown option '--frobnicate'" all "$sine" --frobnicate
expect 2 'needs a value' all "$sine" --radius
expect 2 'must not be negative' all "$sine" --radius -1
expect 2 "'abc' is not a finite number" all "$sine" --radius abc
expect 2 'not a finite number' all "$sine" --radius nanrho
expect 2 'must be positive' all "$sine" --epd-threshold 0
expect 2 'expected conformal, sharp or cad' all "$sine" --mode smooth
expect 2 'lambda must lie in' all "$sine" --position-weight 1.5
expect 2 'must not be 0' all "$sine" --amplitude 0
expect 2 'only for --mode sharp or cad' all "$sine" --amplitude auto
expect 2 'expected 1 to 4096' all "$sine" --threads 0
expect 2 'non-negative integer' all "$sine" --scales 2.5
expect 2 'expected AZ,EL' all "$sine" --view 30
expect 2 'expected WxH' all "$sine" --image-size 300
expect 2 '16 to 8192 pixels' all "$sine" --image-size 100000x10
expect 2 'takes no value' all "$sine" --quiet=yes
expect 2 'unexpected argument' all "$sine" extra
expect 2 'an angle in \[0, 180\] degrees' segment "$sine" --min-crease-angle 200
expect 2 'must not be negative' segment "$sine" --barrier-width -1
expect 2 'non-negative integer' segment "$sine" --min-patch-size 2.5
expect 2 'an angle in \[0, 180\] degrees or auto' lines "$sine" --min-line-angle 200
expect 2 'a contrast in \[0, 1\] or auto' lines "$sine" --min-line-contrast 2
expect 2 "'x' is not a finite number" lines "$sine" --min-line-contrast x

# --- bad files (exit 3), nothing written
expect 3 'no such file' all "$work/missing.ply" -o "$work/o1"
: > "$work/empty.xyz"
expect 3 'is empty' all "$work/empty.xyz" -o "$work/o1"
echo "1 2 3" > "$work/points.txt"
expect 3 "unknown format '.txt'" all "$work/points.txt" -o "$work/o1"
mkdir -p "$work/dir.ply"
expect 3 'is a directory' all "$work/dir.ply" -o "$work/o1"
printf 'ply\nformat ascii 1.0\nelement vertex 1000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n' > "$work/truncated.ply"
expect 3 'truncated: PLY element .vertex. announces 1000' all "$work/truncated.ply" -o "$work/o1"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 500\nproperty float x\nproperty float y\nproperty float z\nend_header\n' > "$work/truncated_binary.ply"
head -c 100 /dev/urandom >> "$work/truncated_binary.ply"
expect 3 'truncated: PLY element .vertex. announces 500' all "$work/truncated_binary.ply" -o "$work/o1"
# malformed headers that crash or hang CGAL 5.5's PLY reader (found by the fuzzer; checked before it)
printf 'ply\nformat ascii 1.0\nproperty float x\nend_header\n' > "$work/property_first.ply"
expect 3 'comes before any element' all "$work/property_first.ply" -o "$work/o1"
printf 'ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nelement face -5\nend_header\n0 0 0\n1 0 0\n' > "$work/negative_count.ply"
expect 3 'bad count' all "$work/negative_count.ply" -o "$work/o1"
head -c 4096 /dev/urandom > "$work/garbage.ply"
expect 3 'malformed|no point|no end_header' all "$work/garbage.ply" -o "$work/o1"
printf 'this is not\na point file\n' > "$work/words.xyz"
expect 3 'malformed|no point' all "$work/words.xyz" -o "$work/o1"
printf 'OFF\n3 1 0\n0 0 0\n1 0\n' > "$work/truncated.off"
expect 3 'truncated: 3 vertices announced, 1 read' all "$work/truncated.off" -o "$work/o1"
python3 -c "
import struct, sys
pts = [(0, 0, 0), (1, 0, 0), (float('nan'), 1, 0), (0, 1, float('inf')), (1, 1, 1)]
head = 'ply\\nformat binary_little_endian 1.0\\nelement vertex %d\\nproperty float x\\nproperty float y\\nproperty float z\\nend_header\\n' % len(pts)
open(sys.argv[1], 'wb').write(head.encode() + b''.join(struct.pack('<3f', *p) for p in pts))" "$work/nan.ply"
expect 3 'NaN or infinite' all "$work/nan.ply" -o "$work/o1"
for i in $(seq 1 50); do echo "1 2 3"; done > "$work/identical.xyz"
expect 3 'coincide: no surface' all "$work/identical.xyz" -o "$work/o1"
printf '0 0 0 0 0 0\n1 0 0 0 0 1\n0 1 0 0 0 1\n' > "$work/zero_normal.xyz"
expect 3 'zero or non-finite normal' all "$work/zero_normal.xyz" -o "$work/o1"
if [ -e "$work/o1" ] && [ -n "$(ls -A "$work/o1")" ]; then
  echo "FAIL: a failed read wrote outputs: $(ls -A "$work/o1")"; failures=$((failures + 1))
fi

# --- degenerate but readable clouds: a defined outcome, never a crash. Without normals, three points or
# a line of points span no surface: no normal can be estimated, an input error (the package marks such
# fits DEGENERATE instead of computing curvature from a placeholder normal)
printf '0 0 0\n1 0 0\n0 1 0\n' > "$work/three.xyz"
expect 3 'span no surface' detect "$work/three.xyz" -o "$work/o3" --quiet
for i in $(seq 0 99); do echo "$i 0 0"; done > "$work/collinear.xyz"
expect 3 'span no surface' lines "$work/collinear.xyz" -o "$work/o4" --quiet
printf '0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n' > "$work/three_normals.xyz"
expect 0 '' detect "$work/three_normals.xyz" -o "$work/o3n" --quiet
# nothing to enhance: exit 0, the enhanced cloud written unchanged, the reason on stderr
expect 0 '' enhance "$work/three_normals.xyz" -o "$work/o3e" --quiet
if [ ! -s "$work/o3e/three_normals_enhanced.ply" ] || ! grep -q 'warning: .*unchanged' "$work/stderr"; then
  echo "FAIL: enhance with no feature line: no _enhanced.ply or no warning ($(cat "$work/stderr"))"; failures=$((failures + 1))
fi
# 80000 copies of one point beside a surface (a scanner's missing returns): they count once, so the
# sine surface keeps its features (CGAL's average spacing and kd-tree overflowed the stack on them)
{ cat "$sine"; for i in $(seq 1 80000); do echo "0 0 0"; done; } > "$work/with_zeros.xyz"
expect 0 '' detect "$work/with_zeros.xyz" -o "$work/o5" --quiet
expect 0 '' detect "$sine" -o "$work/o6" --quiet
if ! cmp -s <(grep -o '"feature_points": [0-9]*' "$work/o5/with_zeros_summary.json") \
            <(grep -o '"feature_points": [0-9]*' "$work/o6/sine_surface_summary.json"); then
  echo "FAIL: 80000 copies of one point changed the number of feature points"; failures=$((failures + 1))
fi

# --- outputs that cannot be written (exit 4), nothing partial
expect 4 'cannot create the output directory' all "$sine" -o /proc/rv3_not_writable --quiet
cp "$sine" "$work/keep.xyz"
before="$(md5sum < "$work/keep.xyz")"
mkdir -p "$work/ro" && chmod 555 "$work/ro"
if [ "$(id -u)" -ne 0 ]; then  # root ignores permissions
  expect 4 'cannot write' curvature "$work/keep.xyz" -o "$work/ro" --quiet
  no_partial "$work/ro"
fi
# an output named like the input is refused, the input kept bitwise
"$tool" curvature "$work/keep.xyz" -o "$work/same" --quiet > /dev/null 2>&1
input_sum="$(md5sum < "$work/same/keep_points.ply")"
expect 4 'refusing to overwrite the input' curvature "$work/same/keep_points.ply" -o "$work/same" --name keep --quiet
[ "$(md5sum < "$work/same/keep_points.ply")" = "$input_sum" ] || { echo "FAIL: the input was modified"; failures=$((failures + 1)); }
no_partial "$work/same"
[ "$(md5sum < "$work/keep.xyz")" = "$before" ] || { echo "FAIL: keep.xyz was modified"; failures=$((failures + 1)); }

# --- a full run on the paper's sine surface: every output, the 2 true lines (one ridge at
# x = pi/2, one valley at x = 3 pi/2), a summary that names them
expect 0 '' all "$sine" -o "$work/run" --render --quiet
for f in points.ply features.ply lines.polylines.txt lines.ply augmented.ply enhanced.ply segments.ply summary.json \
         mean_curvature.png epd.png lines.png before_after.png segments.png; do
  [ -s "$work/run/sine_surface_$f" ] || { echo "FAIL: missing output sine_surface_$f"; failures=$((failures + 1)); }
done
no_partial "$work/run"
summary="$work/run/sine_surface_summary.json"
# the lines' PLY carries the twofold normal of every node: two unit vectors
python3 - "$work/run/sine_surface_lines.ply" <<'EOF' || failures=$((failures + 1))
import sys
lines = open(sys.argv[1]).read().split("\n")
end = lines.index("end_header")
props = [l.split()[-1] for l in lines[:end] if l.startswith("property") and "vertex" not in l]
n = int([l for l in lines if l.startswith("element vertex")][0].split()[-1])
i0, i1 = props.index("side0_nx"), props.index("side1_nx")
bad = 0
for row in lines[end + 1:end + 1 + n]:
    v = [float(x) for x in row.split()]
    for i in (i0, i1):
        if abs(sum(c * c for c in v[i:i + 3]) ** 0.5 - 1.) > 1e-3: bad += 1
if bad: print("FAIL: %d side normals of the lines are not unit vectors" % bad); sys.exit(1)
EOF
# the measures in the lines' PLY: each vertex's sharpness is the angle between its side normals; each
# line's line_length, line_strength, line_sharpness and line_width are the polyline's length, the
# trapezoid integrals of the vertices' strength and sharpness and the mean of their width (float
# precision); the strength is that of the surface, |k_max| = 2 (1 + y/10) / sqrt(1.04) on the crests
# (within 3 %, the MLS accuracy on a cylinder); the summary's min / median / max are the lines'
python3 - "$work/run/sine_surface_lines.ply" "$summary" <<'EOF' || failures=$((failures + 1))
import json, math, sys
lines = open(sys.argv[1]).read().split("\n")
end = lines.index("end_header")
props = [l.split()[-1] for l in lines[:end] if l.startswith("property") and "vertex" not in l]
P = {p: i for i, p in enumerate(props)}
n = int([l for l in lines if l.startswith("element vertex")][0].split()[-1])
by_line = {}
for row in lines[end + 1:end + 1 + n]:
    v = [float(x) for x in row.split()]
    by_line.setdefault(int(v[P["line"]]), []).append(v)
ok = True
def check(cond, what):
    global ok
    if not cond: print("FAIL:", what); ok = False
def near(a, b, rel): return abs(a - b) <= rel * max(abs(a), abs(b), 1e-12)
lengths = []
for l, vs in by_line.items():
    for v in vs:
        s0, s1 = v[P["side0_nx"]:P["side0_nx"] + 3], v[P["side1_nx"]:P["side1_nx"] + 3]
        c = sum(a * b for a, b in zip(s0, s1)) / math.sqrt(sum(a * a for a in s0) * sum(b * b for b in s1))
        check(abs(v[P["sharpness"]] - math.acos(max(-1., min(1., c)))) < 1e-4, "line %d: vertex sharpness" % l)
    length = strength = sharpness = width = surface = 0.
    for a, b in zip(vs, vs[1:]):  # the sine's lines are open
        ds = math.dist(a[0:3], b[0:3])
        length += ds
        strength += 0.5 * ds * (a[P["strength"]] + b[P["strength"]])
        sharpness += 0.5 * ds * (a[P["sharpness"]] + b[P["sharpness"]])
        width += 0.5 * ds * (a[P["width"]] + b[P["width"]])
        surface += ds * (2 + (a[1] + b[1]) / 10) / math.sqrt(1.04)
    m = vs[0]
    check(near(m[P["line_length"]], length, 1e-5), "line %d: line_length %g, polyline %g" % (l, m[P["line_length"]], length))
    check(near(m[P["line_strength"]], strength, 1e-5), "line %d: line_strength" % l)
    check(near(m[P["line_sharpness"]], sharpness, 1e-5), "line %d: line_sharpness" % l)
    check(near(m[P["line_width"]], width / length, 1e-5), "line %d: line_width" % l)
    check(near(strength, surface, 0.03), "line %d: strength %g, surface %g" % (l, strength, surface))
    check(all(v[P["line_length"]] == m[P["line_length"]] for v in vs), "line %d: one line_length" % l)
    lengths.append(length)
lengths.sort()
s = json.load(open(sys.argv[2]))["lines"]["measures"]
check(near(s["length"]["min"], lengths[0], 1e-5) and near(s["length"]["max"], lengths[-1], 1e-5), "summary length range")
for k in ("length", "strength", "sharpness", "width"):
    check(s[k]["min"] <= s[k]["median"] <= s[k]["max"], "summary %s: min <= median <= max" % k)
sys.exit(0 if ok else 1)
EOF
# the paper's criterion alone: runs, and the summary says which criterion gave the points
"$tool" detect "$sine" -o "$work/paper" --criterion paper --quiet > /dev/null 2>&1 || { echo "FAIL: detect --criterion paper"; failures=$((failures + 1)); }
grep -q '"detection_criterion": "paper"' "$work/paper/sine_surface_summary.json" 2>/dev/null \
  || { echo "FAIL: the summary does not name the paper's criterion"; failures=$((failures + 1)); }
grep -q '"curvature_estimator": "implicit_mls"' "$work/paper/sine_surface_summary.json" 2>/dev/null \
  || { echo "FAIL: the paper's criterion does not run on the implicit MLS curvature"; failures=$((failures + 1)); }
python3 - "$summary" "$work/run/sine_surface_lines.polylines.txt" <<'EOF' || failures=$((failures + 1))
import json, math, sys
s = json.load(open(sys.argv[1]))
ok = True
def check(cond, what):
    global ok
    if not cond: print("FAIL:", what); ok = False
check(s["lines"]["ridge_lines"] == 1 and s["lines"]["valley_lines"] == 1, "one ridge and one valley line, got %s" % s["lines"])
check(s["enhancement"]["enhanced_points"] > 0, "enhanced points")
check(abs(s["parameters"]["neighbor_radius"] / s["parameters"]["average_spacing"] - 3) < 1e-6, "r = 3 rho by default")
for line in open(sys.argv[2]):
    v = list(map(float, line.split()))
    n = int(v[0]); xs = v[1::3]
    check(len(v) == 1 + 3 * n, "polyline vertex count")
    mean_x = sum(xs) / n
    check(min(abs(mean_x - math.pi / 2), abs(mean_x - 3 * math.pi / 2)) < 0.1, "line at x = pi/2 or 3pi/2, got %.3f" % mean_x)
sys.exit(0 if ok else 1)
EOF
# the summary's "io": the bytes read are the input's size, the bytes written the outputs' (pictures apart)
python3 - "$summary" "$sine" <<'EOF' || failures=$((failures + 1))
import json, os, sys
s = json.load(open(sys.argv[1]))
io = s["io"]
written = sum(os.path.getsize(f) for f in s["outputs"] if not f.endswith(".png"))
ok = io["read_bytes"] == os.path.getsize(sys.argv[2]) and io["written_bytes"] == written and io["read_seconds"] > 0 \
     and io["write_seconds"] > 0 and io["write_MB_per_s"] > 0
if not ok: print("FAIL: the summary's io:", io, "expected read", os.path.getsize(sys.argv[2]), "written", written)
sys.exit(0 if ok else 1)
EOF
# the significance rule: the sine's two lines are its most pronounced ones, kept by the automatic
# thresholds; a crease angle above theirs (29-31 degrees, the median angle between their side
# normals) drops both, and the summary says which test dropped them
python3 - "$summary" <<'EOF' || failures=$((failures + 1))
import json, sys
g = json.load(open(sys.argv[1]))["lines"]["significance"]
ok = g["kept"] == 2 and g["dropped"] == 0 and g["crease_angle_rule"] == "auto" and g["contrast_rule"] == "auto"
if not ok: print("FAIL: the sine's lines and the automatic significance rule:", g)
sys.exit(0 if ok else 1)
EOF
expect 0 '' lines "$sine" -o "$work/strict" --quiet --min-line-angle 60 --min-line-contrast 0
python3 - "$work/strict/sine_surface_summary.json" <<'EOF' || failures=$((failures + 1))
import json, sys
s = json.load(open(sys.argv[1]))["lines"]
g = s["significance"]
ok = (s["lines"] == 0 and g["kept"] == 0 and g["dropped"] == 2 and g["dropped_below_crease_angle"] == 2
      and g["dropped_below_contrast"] == 0 and g["minimum_crease_angle"] == 60 and g["crease_angle_rule"] == "given")
if not ok: print("FAIL: --min-line-angle 60 on the sine:", s)
sys.exit(0 if ok else 1)
EOF

# a noisy scan without options: the detection widens its radius by itself (the program passes no
# radius unless --radius is given), and still finds the one ridge and one valley. Noise: Gaussian,
# 0.2 rho on every coordinate (rho = 0.0774 for this file), fixed seed.
python3 - "$sine" "$work/noisy.xyz" <<'EOF'
import random, sys
random.seed(5)
with open(sys.argv[2], "w") as f:
    for l in open(sys.argv[1]):
        if l.strip(): f.write(" ".join("%.6f" % (float(c) + 0.2 * 0.0774 * random.gauss(0, 1)) for c in l.split()) + "\n")
EOF
expect 0 '' lines "$work/noisy.xyz" -o "$work/noisy" --quiet
python3 - "$work/noisy/noisy_summary.json" "$work/noisy/noisy_lines.polylines.txt" <<'EOF' || failures=$((failures + 1))
import json, math, sys
s = json.load(open(sys.argv[1]))
ok = s["parameters"]["radius_adapts_to_noise"] is True and s["lines"]["ridge_lines"] == 1 and s["lines"]["valley_lines"] == 1
for line in open(sys.argv[2]):
    v = list(map(float, line.split())); xs = v[1::3]; mean_x = sum(xs) / len(xs)
    ok = ok and min(abs(mean_x - math.pi / 2), abs(mean_x - 3 * math.pi / 2)) < 0.1
if not ok: print("FAIL: noisy sine without options:", s["lines"], s["parameters"])
sys.exit(0 if ok else 1)
EOF

# segment: the sine's ridge (x = pi/2) and valley (x = 3 pi/2) cut it into three strips; every point
# farther than 2 rho (0.155) from both lines is in the patch of its strip, the strips' patches
# differ; the picture is written
expect 0 '' segment "$sine" -o "$work/segment" --min-crease-angle 0 --ascii --render --image-size 400x300 --quiet
[ -s "$work/segment/sine_surface_segments.png" ] || { echo "FAIL: segment: no _segments.png"; failures=$((failures + 1)); }
python3 - "$work/segment/sine_surface_segments.ply" "$work/segment/sine_surface_summary.json" <<'EOF' || failures=$((failures + 1))
import json, math, sys
header, body = open(sys.argv[1]).read().split("end_header\n")
props = [l.split()[-1] for l in header.split("\n") if l.startswith("property")]
x, col = props.index("x"), props.index("patch")
strips = {}
for row in (l.split() for l in body.split("\n") if l.strip()):
    px = float(row[x])
    if min(abs(px - math.pi / 2), abs(px - 3 * math.pi / 2)) < 0.155: continue
    strips.setdefault((px > math.pi / 2) + (px > 3 * math.pi / 2), set()).add(int(row[col]))
patches = json.load(open(sys.argv[2]))["segmentation"]["patches"]
ok = patches == 3 and len(strips) == 3 and all(len(p) == 1 for p in strips.values()) \
     and len(set.union(*strips.values())) == 3
if not ok: print("FAIL: segment: %s patches, patches by strip %s" % (patches, strips))
sys.exit(0 if ok else 1)
EOF

# PLY properties of the input survive: a PLY with an extra property keeps it in the outputs
python3 - "$sine" "$work/extra.ply" <<'EOF'
import sys
pts = [l.split() for l in open(sys.argv[1]) if l.strip()]
with open(sys.argv[2], "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\nproperty int scan_id\nend_header\n" % len(pts))
    for i, p in enumerate(pts): f.write("%s %s %s %d\n" % (p[0], p[1], p[2], i % 7))
EOF
expect 0 '' curvature "$work/extra.ply" -o "$work/extra" --ascii --quiet
grep -q 'property int scan_id' "$work/extra/extra_points.ply" \
  || { echo "FAIL: the input's PLY property scan_id was lost"; failures=$((failures + 1)); }
grep -q 'property float mean_curvature' "$work/extra/extra_points.ply" \
  || { echo "FAIL: no mean_curvature property"; failures=$((failures + 1)); }

# stray points: three points far off the sine surface are flagged outlier = 1 in _points.ply and
# counted in the summary; no point of the surface is
python3 - "$sine" "$work/strays.xyz" <<'EOF'
import sys
lines = [l for l in open(sys.argv[1]) if l.strip()]
with open(sys.argv[2], "w") as f:
    f.writelines(lines)
    for z in (1e3, 2e3, -1e3): f.write("1 1 %g\n" % z)
EOF
expect 0 '' curvature "$work/strays.xyz" -o "$work/strays" --ascii --quiet
python3 - "$work/strays/strays_points.ply" "$work/strays/strays_summary.json" <<'EOF' || failures=$((failures + 1))
import json, sys
header, body = open(sys.argv[1]).read().split("end_header\n")
props = [l.split()[-1] for l in header.split("\n") if l.startswith("property")]
rows = [l.split() for l in body.split("\n") if l.strip()]
z, col = props.index("z"), props.index("outlier")
flagged = [abs(float(r[z])) > 100. for r in rows if r[col] == "1"]
count = json.load(open(sys.argv[2])).get("stray_points")
ok = len(flagged) == 3 and all(flagged) and count == 3
if not ok: print("FAIL: stray points: %d flagged (%d far off the surface), summary stray_points %s" % (len(flagged), sum(flagged), count))
sys.exit(0 if ok else 1)
EOF

# --- sample: a cube mesh (12 triangles) to a cloud of the requested size; noise drops the normals
printf 'OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n' > "$work/cube.off"
expect 0 '' sample "$work/cube.off" -o "$work/sample" --points 2000 --blur 2 --ascii --quiet
grep -q 'element vertex 2000' "$work/sample/cube_blurred.ply" && grep -q 'property double nx' "$work/sample/cube_blurred.ply" \
  || { echo "FAIL: sample: expected 2000 points with normals"; failures=$((failures + 1)); }
expect 0 '' sample "$work/cube.off" -o "$work/sample" --points 2000 --noise 0.2 --ascii --quiet
grep -q 'property double nx' "$work/sample/cube_noisy.ply" && { echo "FAIL: sample --noise kept the normals"; failures=$((failures + 1)); }
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n' > "$work/quad.off"
expect 3 'triangle' sample "$work/quad.off" -o "$work/sample" --quiet
expect 2 'expected 100 to 1e8' sample "$work/cube.off" --points 5
# --sampling random without blur: 2000 points on the unit cube's surface (inside [0, 1]^3, one coordinate
# 0 or 1) with unit normals; scans: about the requested number of points (the scan planes keep a share
# of a dense sample planned for it: within 20 %)
expect 0 '' sample "$work/cube.off" -o "$work/random" --points 2000 --sampling random --ascii --quiet
expect 0 '' sample "$work/cube.off" -o "$work/scans" --points 2000 --sampling scans --scan-gap 3 --ascii --quiet
python3 - "$work/random/cube_sample.ply" "$work/scans/cube_sample.ply" <<'EOF' || failures=$((failures + 1))
import sys
def rows(f):
    header, body = open(f).read().split("end_header\n")
    return [list(map(float, l.split())) for l in body.split("\n") if l.strip()]
r, s = rows(sys.argv[1]), rows(sys.argv[2])
inside = all(-1e-9 <= c <= 1. + 1e-9 for p in r for c in p[:3])
on_cube = all(any(abs(c) < 1e-9 or abs(c - 1.) < 1e-9 for c in p[:3]) for p in r)
unit = all(abs(sum(c * c for c in p[3:6]) - 1.) < 1e-9 for p in r)
ok = len(r) == 2000 and inside and on_cube and unit and 1600 <= len(s) <= 2400
if not ok: print("FAIL: sample --sampling: random %d points (inside %s, on the cube %s, unit normals %s), scans %d points" % (len(r), inside, on_cube, unit, len(s)))
sys.exit(0 if ok else 1)
EOF
expect 2 'expected even, random or scans' sample "$work/cube.off" --sampling grid
expect 2 'expected 1 to 50 spacings' sample "$work/cube.off" --sampling scans --scan-gap 0.5

# --twofold-normals: the augmented cloud holds each inserted node twice, at one position, with the
# normals of its two sides; on the blurred cube every node lies on an edge between two faces, so the two
# normals lean toward two different axes (the faces' normals), where a node inserted once has one normal
expect 0 '' lines "$work/sample/cube_blurred.ply" -o "$work/once" --ascii --quiet
expect 0 '' lines "$work/sample/cube_blurred.ply" -o "$work/twofold" --ascii --quiet --twofold-normals
python3 - "$work/sample/cube_blurred.ply" "$work/once/cube_blurred_summary.json" "$work/twofold/cube_blurred_augmented.ply" <<'EOF' || failures=$((failures + 1))
import json, sys
def rows(f):
    header, body = open(f).read().split("end_header\n")
    return [list(map(float, l.split())) for l in body.split("\n") if l.strip()]
n_in = len(rows(sys.argv[1]))
once, extra = json.load(open(sys.argv[2]))["lines"]["augmented_points"] - n_in, rows(sys.argv[3])[n_in:]
pairs = [(extra[k], extra[k + 1]) for k in range(0, len(extra) - 1, 2)]
axis = lambda p: max(range(3), key=lambda c: abs(p[3 + c]))
split = sum(axis(a) != axis(b) for a, b in pairs)
ok = once > 0 and len(extra) == 2 * once and all(a[:3] == b[:3] for a, b in pairs) and split >= 0.9 * len(pairs)
if not ok: print("FAIL: --twofold-normals: %d points inserted (once: %d), two faces' normals at %d of %d pairs" % (len(extra), once, split, len(pairs)))
sys.exit(0 if ok else 1)
EOF

# --outputs: only the files asked for, and the summary; the same lines as the run that writes everything
expect 2 "unknown output 'picture'" all "$work/sample/cube_blurred.ply" -o "$work/some" --outputs lines,picture
expect 0 '' all "$work/sample/cube_blurred.ply" -o "$work/some" --ascii --quiet --outputs lines,enhanced
written="$(cd "$work/some" && ls | sort | tr '\n' ' ')"
expected="cube_blurred_enhanced.ply cube_blurred_lines.ply cube_blurred_lines.polylines.txt cube_blurred_summary.json "
if [ "$written" != "$expected" ]; then
  echo "FAIL: --outputs lines,enhanced wrote '$written' (expected '$expected')"; failures=$((failures + 1))
fi
if ! cmp -s "$work/some/cube_blurred_lines.polylines.txt" "$work/once/cube_blurred_lines.polylines.txt"; then
  echo "FAIL: --outputs changed the lines"; failures=$((failures + 1))
fi

# --- a 10^5-point scan with every defect at once (issue 16): the blurred cube with 2 % uniform
# outliers in its bounding box (random normals), 2000 exact copies of one point and 500 of a scanner's
# (0,0,0), three in four of the points with x < 0.5 dropped (a density step) and one point 10^6 away.
# `all` must exit 0, write its outputs, find lines and stay below 1 GiB of resident memory (10 kB per
# point: a leak or a quadratic structure would reach it, the working set of a run does not).
expect 0 '' sample "$work/cube.off" -o "$work/sweep" --points 100000 --blur 2 --ascii --quiet
python3 - "$work/sweep/cube_blurred.ply" "$work/sweep/mixed.ply" <<'EOF'
import random, sys
random.seed(7)
lines = open(sys.argv[1]).read().split("\n")
end = lines.index("end_header")
pts = [list(map(float, l.split()[:6])) for l in lines[end + 1:] if l.strip()]
pts = [p for p in pts if p[0] >= 0.5 or random.random() < 0.25]
n = len(pts)
for _ in range(n // 50):
    pts.append([random.uniform(0, 1) for _ in range(3)] + [random.gauss(0, 1) for _ in range(3)])
pts += [pts[0][:] for _ in range(2000)] + [[0, 0, 0, 0, 0, 1] for _ in range(500)] + [[1e6, 0, 0, 0, 0, 1]]
with open(sys.argv[2], "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\n"
            "property double nx\nproperty double ny\nproperty double nz\nend_header\n" % len(pts))
    for p in pts: f.write(" ".join("%.9g" % c for c in p) + "\n")
EOF
python3 - "$tool" "$work/sweep/mixed.ply" "$work/sweep/out" <<'EOF' || failures=$((failures + 1))
import json, os, resource, subprocess, sys
rc = subprocess.call([sys.argv[1], "all", sys.argv[2], "-o", sys.argv[3], "--quiet"])
peak_mib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.
s = json.load(open(os.path.join(sys.argv[3], "mixed_summary.json")))
found = s["lines"]["ridge_lines"] + s["lines"]["valley_lines"]
ok = rc == 0 and found > 0 and peak_mib < 1024 and os.path.exists(os.path.join(sys.argv[3], "mixed_enhanced.ply"))
print("  defect sweep: exit %d, %d lines, peak %.0f MiB" % (rc, found, peak_mib))
if not ok: print("FAIL: defect sweep")
sys.exit(0 if ok else 1)
EOF

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "all command-line checks passed"
