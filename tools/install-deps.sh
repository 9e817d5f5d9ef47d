#!/usr/bin/env bash
# Installs every build and test dependency of texgraph from Debian 12 packages.
# Both README commands call this script; it is idempotent and needs root (or sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
PKGS=(
  build-essential cmake ninja-build pkg-config git clang-format
  # PNG and EXR are read and written with libpng and OpenEXR directly; OpenImageIO (the other formats,
  # resampling, the contact sheet) is a module loaded only when a graph needs it
  libpng-dev libopenexr-dev libopenimageio-dev openimageio-tools python3-openimageio zlib1g-dev
  nlohmann-json3-dev libembree-dev libglm-dev libspdlog-dev libfmt-dev
  libtbb-dev libcli11-dev libassimp-dev
  # the automatic UV layout flattens charts with CGAL (header-only) on Eigen; CGAL needs GMP and MPFR
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  pybind11-dev python3-dev python3-numpy
  # OpenImageIO's CMake config names OpenCV's include folder; without the headers CMake refuses to
  # generate. libopencv-core-dev is the smallest package that provides that folder.
  libopencv-core-dev
  # the contact sheet labels are rendered with this font
  fonts-dejavu-core
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
