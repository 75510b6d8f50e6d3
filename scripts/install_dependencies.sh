#!/usr/bin/env bash
# Installs the Debian 12 packages the package needs, only those that are missing (safe to re-run).
set -euo pipefail
packages=(g++ make cmake libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev libtbb-dev libpng-dev ccache python3)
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
# meshes of CGAL's data set used by the tests and the demo (fandisk), into data/cgal/ (git-ignored)
bash "$(cd "$(dirname "$0")" && pwd)/fetch_cgal_data.sh"
