#!/usr/bin/env bash
# Installs what only the tests need (tools/test.sh calls it after tools/install-deps.sh): Debian 12
# packages in one list per area, so each can be read (and merged) on its own. Idempotent; needs root
# (or sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
PKGS=()
# Blender add-on tests (tests/blender): Debian's Blender 3.4 headless; xvfb for the README's panel
# screenshot (tools/blender/make_screenshots.sh).
PKGS+=(blender xvfb xauth)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
