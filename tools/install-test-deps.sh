#!/usr/bin/env bash
# Installs what only the test suite needs (tools/test.sh calls it after tools/install-deps.sh):
# independent readers that every written file must satisfy. Debian 12 packages; idempotent; needs root
# (or sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
PKGS=(
  # Image readers that share no code with texgraph's writers: pngcheck (every chunk and CRC), ImageMagick
  # (with the extra codecs, for EXR), libpng's headers (a reader that goes to png_read_end), Pillow,
  # libtiff's and libjpeg-turbo's command-line decoders, OpenEXR's tools.
  pngcheck imagemagick libmagickcore-6.q16-6-extra libpng-dev python3-pil libtiff-tools
  libjpeg-turbo-progs openexr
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
