#!/usr/bin/env bash
# Test-only dependencies, kept out of the main job's install: Chromium (the report page is tested in it,
# headless) and playwright-core (npm) to drive it; plus what --report itself needs. Idempotent; needs
# root (or sudo). Called by tools/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
PKGS=(chromium fonts-dejavu-core)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
fi
bash tools/install-report-deps.sh
PLAYWRIGHT_VERSION=1.66.0
root=$(npm root -g)
have=$(node -p "require('$root/playwright-core/package.json').version" 2>/dev/null || true)
if [ "$have" != "$PLAYWRIGHT_VERSION" ]; then
  # playwright-core never downloads a browser of its own: the test points it at Debian's Chromium.
  $SUDO npm install -g --no-fund --no-audit "playwright-core@$PLAYWRIGHT_VERSION"
fi
