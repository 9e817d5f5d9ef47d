#!/usr/bin/env bash
# Fresh Debian 12 machine -> the whole test suite: installs dependencies, builds everything and runs ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/install-test-deps.sh
cmake --preset release
cmake --build --preset release
ctest --preset release "$@"
