#!/bin/bash
# Install the Debian packages PERI_SHALE needs (Debian 12 or newer).
#
#   tools/install-deps.sh           build lmp, run the decks, draw the figures,
#                                   the Python workflow (what tools/demo.sh needs)
#   tools/install-deps.sh --tests   and what only the test suite needs:
#                                   GoogleTest with GoogleMock, libyaml (LAMMPS's
#                                   force-style harness), valgrind, clang-format
#
# Idempotent: packages already present are skipped; nothing is done when all
# are. Everything is installed with --no-install-recommends, so this list is
# the whole of what a minimal Debian (debootstrap minbase plus git) lacks.
set -euo pipefail

# compiler and build; LAMMPS's source comes with apt-get source (dpkg-dev
# unpacks it; xz-utils and gzip its tarballs; the keyring checks the index)
PKGS=(g++ make cmake ccache pkg-config dpkg-dev xz-utils gzip debian-archive-keyring
      # MPI, linear algebra, the pictures of dump image
      openmpi-bin libopenmpi-dev libeigen3-dev libpng-dev libjpeg-dev zlib1g-dev
      # figures and the Python workflow (Debian's python3, not another one on PATH)
      python3 python3-numpy python3-matplotlib gnuplot-nox bc)
TEST_PKGS=(libgtest-dev libgmock-dev googletest libyaml-dev valgrind clang-format)

case "${1:-}" in
  --tests) PKGS+=("${TEST_PKGS[@]}") ;;
  "") ;;
  *) echo "install-deps: unknown argument '$1' (use no argument or --tests)" >&2; exit 2 ;;
esac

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
