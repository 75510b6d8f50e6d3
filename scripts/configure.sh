#!/usr/bin/env bash
# Configures the shared build tree (build/ at the top of the checkout), with ccache when present.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
# ccache: paths relative to the checkout, so that clones (CI) share hits, also for -g builds
export CCACHE_BASEDIR="$top" CCACHE_NOHASHDIR=1
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" > "$top/build.configure.log" 2>&1 \
  || { cat "$top/build.configure.log"; exit 1; }
