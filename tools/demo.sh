#!/usr/bin/env bash
# Fresh Debian 12 machine -> the default scratch-map job: installs dependencies, builds, and runs
# `graphrun scratch_default.json`; prints where the seven outputs are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target graphrun
out="${OUT:-$PWD/out/scratch_default}"
./build/release/bin/graphrun scratch_default.json --out "$out" "$@"
echo "outputs in $out:"
ls -l "$out"
