#!/usr/bin/env bash
# Installs what only the test suite needs (tools/test.sh calls it after tools/install-deps.sh):
# independent readers that every written file must satisfy, Blender (its glTF importer and Cycles read the
# .glb files), Chromium (the report page is tested in it, headless) and Node.js with npm packages under
# build/npm/ (ignored by git): the Khronos glTF-Validator, and playwright-core, which drives Debian's
# Chromium (it never downloads a browser of its own). Plus what --report itself needs
# (tools/install-report-deps.sh). Debian 12 packages and npm; idempotent; needs root (or sudo).
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
PKGS=(
  # Image readers that share no code with texgraph's writers: pngcheck (every chunk and CRC), ImageMagick
  # (with the extra codecs, for EXR), libpng's headers (a reader that goes to png_read_end), Pillow,
  # libtiff's and libjpeg-turbo's command-line decoders, OpenEXR's tools.
  pngcheck imagemagick libmagickcore-6.q16-6-extra libpng-dev python3-pil libtiff-tools
  libjpeg-turbo-progs openexr
  # Blender: its glTF importer and Cycles read the .glb files.
  blender
  # The report page in a browser.
  chromium fonts-dejavu-core
)
# Debian's npm depends on Debian's nodejs; a machine that already has Node with npm keeps it.
command -v npm > /dev/null || PKGS+=(nodejs npm)
# The Slurm test (tests/shard/slurm_cluster_test.sh) starts a one-node cluster of these on localhost.
PKGS+=(slurm-wlm munge)
# Blender add-on tests (tests/blender): xvfb for the test with a window and the README's panel screenshot
# (tools/blender/make_screenshots.sh).
PKGS+=(xvfb xauth)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  # Other installs may hold dpkg's lock for a while on a shared machine: wait for it rather than fail.
  $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
fi
NPM_PREFIX=build/npm
NPM_PKGS=(gltf-validator playwright-core@1.66.0)
npm_missing=()
for p in "${NPM_PKGS[@]}"; do
  [ -f "$NPM_PREFIX/node_modules/${p%@*}/package.json" ] || npm_missing+=("$p")
done
if [ ${#npm_missing[@]} -gt 0 ]; then
  mkdir -p "$NPM_PREFIX"
  npm install --prefix "$NPM_PREFIX" --no-audit --no-fund --loglevel=error "${npm_missing[@]}"
fi
bash tools/install-report-deps.sh
