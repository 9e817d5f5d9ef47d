#!/usr/bin/env bash
# Installs what only the tests need (not the main job): Node.js with the Khronos glTF-Validator from npm
# (into build/npm/, ignored by git) and Blender (its glTF importer and Cycles check model.glb).
# Idempotent; needs root (or sudo) for the Debian packages. tools/test.sh calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
PKGS=(blender)
# Debian's npm depends on Debian's nodejs; a machine that already has Node with npm keeps it.
command -v npm > /dev/null || PKGS+=(nodejs npm)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
NPM_PREFIX=build/npm
NPM_PKGS=(gltf-validator)
npm_missing=()
for p in "${NPM_PKGS[@]}"; do
  [ -f "$NPM_PREFIX/node_modules/$p/package.json" ] || npm_missing+=("$p")
done
if [ ${#npm_missing[@]} -gt 0 ]; then
  mkdir -p "$NPM_PREFIX"
  npm install --prefix "$NPM_PREFIX" --no-audit --no-fund --loglevel=error "${npm_missing[@]}"
fi
