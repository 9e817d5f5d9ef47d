#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in their own folder and runs each for a fixed time.
#   tests/fuzz/run_fuzzers.sh [BUILD_DIR] [SECONDS_PER_TARGET]
# Crashes are written to BUILD_DIR/artifacts/ and fail the run; copy each into regressions/<target>/
# (where replay_<target> runs it in every build) once it is fixed.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/fuzz}
seconds=${2:-60}
# FUZZ_SEED: libFuzzer's -seed; 0 (the default) draws one. CI fixes it so a red run can be replayed.
seed=${FUZZ_SEED:-0}
targets=(graph set_value scene)
CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTEXGRAPH_BUILD_FUZZERS=ON \
  -DTEXGRAPH_BUILD_BENCHMARKS=OFF -DTEXGRAPH_BUILD_PYTHON=OFF \
  "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -Wno-unknown-warning-option" > "$build.configure.log"
cmake --build "$build" --target "${targets[@]/#/fuzz_}"
python3 tests/fuzz/make_seeds.py "$build/seeds"
mkdir -p "$build/artifacts"
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=0
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t"
  log="$build/fuzz_$t.log"
  # libFuzzer refuses a corpus folder that does not exist, and git keeps no empty folder: a target
  # without regressions yet has no tests/fuzz/regressions/<target> in a fresh clone.
  inputs=("$build/corpus/$t" "$build/seeds/$t")
  if [ -d "tests/fuzz/regressions/$t" ]; then inputs+=("tests/fuzz/regressions/$t"); fi
  if "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -seed="$seed" -timeout=20 -rss_limit_mb=3072 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$t-" "${inputs[@]}" > "$log" 2>&1; then
    echo "fuzz_$t: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') executions in ${seconds} s, no crash"
  else
    failed=1
    echo "fuzz_$t: FAILED; the input is in $build/artifacts/; the report:"
    grep -E -A30 'ERROR|deadly signal|Test unit written' "$log" | head -60
  fi
done
exit $failed
