#!/usr/bin/env bash
# Installs the Debian packages dustflow needs, idempotently (only what is missing).
# Then builds the optimised SUNDIALS of scripts/build_sundials.sh (once; cached in .deps/).
# Usage: scripts/setup.sh        (run as root, or with sudo available)
set -euo pipefail
PKGS=(build-essential cmake pkg-config
      libsundials-dev libeigen3-dev libsuitesparse-dev
      libnetcdf-dev netcdf-bin libtomlplusplus-dev libcli11-dev libudunits2-dev
      libgtest-dev libgmock-dev libbenchmark-dev libboost-dev libgsl-dev libopenmpi-dev openmpi-bin
      python3-xarray python3-netcdf4 python3-matplotlib python3-scipy python3-numpy
      python3-pandas python3-pytest pybind11-dev python3-pybind11 python3-dev
      ffmpeg
      python3-sphinx python3-myst-parser python3-sphinx-rtd-theme python3-nbsphinx  # docs/
      jupyter-nbconvert python3-ipykernel python3-nbformat pandoc
      chromium chromium-driver python3-selenium                                     # docs/ browser test
      clang libclang-rt-14-dev valgrind heaptrack)  # tests/fuzz/run.sh, scripts/soak.sh
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PKGS[@]} Debian packages present"
  bash "$(dirname "$0")/build_sundials.sh"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
bash "$(dirname "$0")/build_sundials.sh"
