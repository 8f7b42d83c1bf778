#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in ./build-fuzz and runs each one for N seconds
# (default 60) on a scratch copy of its seed corpus in fuzz/corpus/, so the checked-in seeds never change.
# Fails when any target finds a crash, leak, timeout or out-of-memory; the reproducing input is kept in
# build-fuzz/artifacts/.
# Usage: scripts/run-fuzz.sh [seconds]    (JOBS=n sets the build parallelism, default nproc)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
targets=(robot scene tasks trajectory distance formats info)

bash scripts/setup-debian.sh clang libclang-rt-14-dev
# Release-like speed, but assertions (Eigen's index checks among them) stay on: a failed assert is a finding.
cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DKNOTSPAN_FUZZ=ON \
  -DKNOTSPAN_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" >/dev/null
cmake --build build-fuzz -j"${JOBS:-$(nproc)}" --target knotspan_fuzzers

work="$(mktemp -d /tmp/knotspan-fuzz.XXXXXX)"
# The targets write every input to a file; keep those writes in memory when /dev/shm exists.
scratch="$(mktemp -d /dev/shm/knotspan-fuzz.XXXXXX 2>/dev/null || mktemp -d /tmp/knotspan-scratch.XXXXXX)"
trap 'rm -rf "$work" "$scratch"' EXIT
rm -rf build-fuzz/artifacts
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0"
failed=()
for t in "${targets[@]}"; do
  dir="$work/$t"
  mkdir -p "$dir/corpus" "$dir/artifacts" "$scratch/$t"
  cp fuzz/corpus/"$t"/* "$dir/corpus/"
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
    -artifact_prefix="$dir/artifacts/")
  [ -f "fuzz/dict/$t.dict" ] && args+=(-dict="fuzz/dict/$t.dict")
  status=0
  KNOTSPAN_FUZZ_SCRATCH="$scratch/$t" "./build-fuzz/fuzz/fuzz_$t" "${args[@]}" "$dir/corpus" \
    >"$dir/log" 2>&1 || status=$?
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log" | tail -n 1)"
  if [ "$status" -ne 0 ] || [ -n "$(ls -A "$dir/artifacts")" ]; then
    failed+=("$t")
    mkdir -p build-fuzz/artifacts/"$t"
    cp "$dir"/artifacts/* build-fuzz/artifacts/"$t"/ 2>/dev/null || true
    cp "$dir/log" build-fuzz/artifacts/"$t"/fuzz.log
    echo "fuzz_$t: FAILED (exit $status) after ${runs:-?} executions;" \
      "input and log in build-fuzz/artifacts/$t/" >&2
    grep -E "^(==[0-9]+==ERROR|SUMMARY|fuzz:|fuzz_distance:)|runtime error" "$dir/log" | head -n 5 >&2 || true
  else
    echo "fuzz_$t: ok, ${runs:-?} executions in ${seconds}s"
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "run-fuzz: findings in ${failed[*]}; reproduce with ./build-fuzz/fuzz/fuzz_<target> <input file>" >&2
  exit 1
fi
