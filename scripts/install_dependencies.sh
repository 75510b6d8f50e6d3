#!/usr/bin/env bash
# Installs the Debian 12 packages that the README's commands need, only those that are missing (safe to
# re-run). Every package of the project is named here, and nowhere else:
#   install_dependencies.sh           the build, the tests, the program and the demo
#   install_dependencies.sh --fuzz    the libFuzzer targets only (scripts/run_fuzzers.sh)
set -euo pipefail
# build, tests, program (libpng: its PNG pictures; nlohmann-json3-dev: its JSON summary; libcli11-dev: its
# command line; python3: the checks of tools/Ridge_valley_3/test/test_cli.sh), manual (doxygen, and
# libjs-mathjax so that its formulas render offline)
base=(g++ make cmake libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev libtbb-dev libpng-dev
      nlohmann-json3-dev libcli11-dev ccache python3 doxygen libjs-mathjax)
# clang 14 provides -fsanitize=fuzzer, but its runtime libraries (libclang_rt.fuzzer, .asan_static, ...)
# are in libclang-rt-14-dev, which clang-14 only recommends: --no-install-recommends leaves it out
fuzz=(clang libclang-rt-14-dev libgmp-dev libmpfr-dev libeigen3-dev libcgal-dev libboost-dev)
packages=("${base[@]}")
with_data=1
if [ "${1:-}" = --fuzz ]; then packages=("${fuzz[@]}"); with_data=0; fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing missing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# meshes of CGAL's data set used by the tests and the demo, into data/cgal/ (git-ignored)
[ "$with_data" -eq 0 ] || bash "$(cd "$(dirname "$0")" && pwd)/fetch_cgal_data.sh"
