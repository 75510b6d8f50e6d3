#!/usr/bin/env bash
# Configures the shared build tree (build/ at the top of the checkout), with ccache when present.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" > "$top/build.configure.log" 2>&1 \
  || { cat "$top/build.configure.log"; exit 1; }
