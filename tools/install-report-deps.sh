#!/usr/bin/env bash
# What `graphrun GRAPH --report` needs for its 3D view: Node's npm (Debian) and @google/model-viewer
# (npm registry, installed globally under `npm root -g`). graphrun copies the viewer's script into every
# report it writes, so the page needs no network. Idempotent; needs root (or sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
MODEL_VIEWER_VERSION=4.4.0
if ! command -v npm >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends nodejs npm
fi
root=$(npm root -g)
have=$(node -p "require('$root/@google/model-viewer/package.json').version" 2>/dev/null || true)
if [ "$have" != "$MODEL_VIEWER_VERSION" ]; then
  $SUDO npm install -g --no-fund --no-audit "@google/model-viewer@$MODEL_VIEWER_VERSION"
fi
