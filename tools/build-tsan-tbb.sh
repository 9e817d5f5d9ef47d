#!/usr/bin/env bash
# Builds Debian 12's own oneTBB source package with ThreadSanitizer into build/tbb-tsan, for the tsan
# preset. Debian's libtbb is not instrumented, so TSan cannot see its task hand-offs and reports every
# parallel_for and task_group as a race in the caller's code; with this build linked first (the tsan
# preset's CMAKE_PREFIX_PATH and the test preset's LD_LIBRARY_PATH) the reports are about texgraph.
# Needs the Debian source repository (deb-src, added here if missing) and root or sudo for apt.
# Not part of the build or of CI's required stages: a developer tool, run once per machine.
set -euo pipefail
cd "$(dirname "$0")/.."
PREFIX=${1:-$PWD/build/tbb-tsan}
if [ -f "$PREFIX/lib/libtbb.so.12" ]; then
  echo "tsan tbb: already built in $PREFIX"
  exit 0
fi
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
if ! grep -rqs "deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/; then
  sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources |
    $SUDO tee /etc/apt/sources.list.d/debian-src.sources > /dev/null
  $SUDO apt-get update -qq
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -qq onetbb > /dev/null 2>&1)
src=$(find "$work" -maxdepth 1 -type d -name 'onetbb-*' | head -1)
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_TEST=OFF \
  -DTBB_STRICT=OFF -DTBB_SANITIZE=thread -DCMAKE_INSTALL_PREFIX="$PREFIX" -DCMAKE_INSTALL_LIBDIR=lib > /dev/null
cmake --build "$work/build"
cmake --install "$work/build" > /dev/null
echo "tsan tbb: installed in $PREFIX"
