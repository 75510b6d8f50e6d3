#!/usr/bin/env bash
# Fetches meshes of CGAL's data set (Debian package libcgal-demo, data/meshes/) into data/cgal/:
# the CAD parts fandisk (the blurred input of the enhancement tests and of the demo), joint, rotor,
# couplingdown, anchor and part (the detection tests and benchmarks), and elephant with and without
# holes (the detection test of open rims); and the freeform models of the line significance benchmark,
# armadillo, bunny00 (data/meshes/) and the kitten scan (data/points_3/kitten.xyz). Does nothing if they
# are already there (safe to re-run). Needs apt-get (Debian 12) and dpkg-deb; no root needed unless
# the package lists must be updated.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
dest="$top/data/cgal"
# paths inside CGAL's data/ directory; each is copied to data/cgal/ under its file name
meshes=(meshes/fandisk.off meshes/joint.off meshes/rotor.off meshes/couplingdown.off meshes/anchor.off meshes/part.off
        meshes/elephant.off meshes/elephant-with-holes.off meshes/armadillo.off meshes/bunny00.off points_3/kitten.xyz)

missing=()
for m in "${meshes[@]}"; do
  [ -s "$dest/$(basename "$m")" ] || missing+=("$m")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "CGAL data already in $dest (${meshes[*]})"
  exit 0
fi

fail() {
  echo "fetch_cgal_data.sh: ERROR: $*" >&2
  echo "fetch_cgal_data.sh: could not fetch ${missing[*]} from Debian's libcgal-demo into $dest" >&2
  exit 1
}
command -v apt-get >/dev/null 2>&1 || fail "apt-get not found (Debian/Ubuntu needed; or copy the meshes from CGAL's data/meshes/ by hand)"
command -v dpkg-deb >/dev/null 2>&1 || fail "dpkg-deb not found"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "Fetching ${missing[*]} from Debian's libcgal-demo package"
# apt-get download writes to the current directory; as root it may warn that the _apt user cannot
# access it (harmless). If the package lists are missing or stale, update them once and retry.
if ! (cd "$tmp" && apt-get download -qq libcgal-demo >/dev/null 2>"$tmp/apt.log"); then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "apt-get download failed; updating the package lists once and retrying"
  $SUDO apt-get update -qq || fail "apt-get update failed"
  (cd "$tmp" && apt-get download -qq libcgal-demo >/dev/null 2>"$tmp/apt.log") ||
    { cat "$tmp/apt.log" >&2; fail "apt-get download libcgal-demo failed"; }
fi
deb="$(find "$tmp" -maxdepth 1 -name 'libcgal-demo_*.deb' | head -n 1)"
[ -n "$deb" ] || fail "apt-get download produced no libcgal-demo .deb"

# the package holds CGAL's data directory as one archive, usr/share/doc/libcgal-dev/data.tar.gz
dpkg-deb -x "$deb" "$tmp/root" || fail "dpkg-deb -x $deb failed"
archive="$(find "$tmp/root" -name 'data.tar.gz' | head -n 1)"
[ -n "$archive" ] || fail "no data.tar.gz in $deb"
members=()
for m in "${missing[@]}"; do members+=("data/$m"); done
mkdir -p "$tmp/data"
tar xzf "$archive" -C "$tmp/data" "${members[@]}" || fail "tar could not extract ${members[*]} from $archive"

mkdir -p "$dest"
for m in "${missing[@]}"; do
  b="$(basename "$m")"
  [ -s "$tmp/data/data/$m" ] || fail "$m is empty or missing in $archive"
  cp "$tmp/data/data/$m" "$dest/$b.part" && mv "$dest/$b.part" "$dest/$b"
done
echo "CGAL data in $dest: ${meshes[*]} (from $(basename "$deb"))"
