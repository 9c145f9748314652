#!/bin/bash
# Install the Debian packages PERI_SHALE needs to build, test and plot.
# Idempotent: packages already present are skipped; nothing is done when all are.
set -euo pipefail

PKGS=(g++ cmake make ccache pkg-config dpkg-dev
      openmpi-bin libopenmpi-dev libeigen3-dev
      libpng-dev libjpeg-dev zlib1g-dev gzip
      libgtest-dev googletest libyaml-dev
      gnuplot-nox python3 python3-numpy python3-matplotlib xz-utils valgrind bc)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
