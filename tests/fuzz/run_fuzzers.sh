#!/usr/bin/env bash
# Runs each libFuzzer harness built by the fuzz preset (make fuzz) for FUZZ_SECONDS, both at once
# (one core each), from the committed corpus copied into build/fuzz/corpus (where the inputs
# libFuzzer adds are kept between runs), and prints each one's executions, their rate and (for the
# C API) the calls made. The library is a shared object built with clang's shared sanitizer
# runtime, which must be loaded first (LD_PRELOAD). Fails if a harness finds a crash.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${FUZZ_SECONDS:-60}
bin=build/fuzz/tests/fuzz
runtime=$(clang++ -print-file-name=libclang_rt.asan-x86_64.so)
for harness in capi snapshot; do
  mkdir -p build/fuzz/corpus/$harness
  cp -n tests/fuzz/corpus/$harness/* build/fuzz/corpus/$harness/ 2>/dev/null || true
done
pids=()
for harness in capi snapshot; do
  echo "fuzz_$harness: $seconds s from $(ls build/fuzz/corpus/$harness | wc -l) inputs"
  (cd build/fuzz && LD_PRELOAD="$runtime" ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
     "../../$bin/fuzz_$harness" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix=crash-$harness- \
     "corpus/$harness" > "fuzz_$harness.log" 2>&1) &
  pids+=($!)
done
status=0
k=0
for harness in capi snapshot; do
  log=build/fuzz/fuzz_$harness.log
  if ! wait "${pids[$k]}"; then
    status=1
    echo "fuzz_$harness FOUND A CRASH (build/fuzz/crash-$harness-*):"
    tail -40 "$log"
  fi
  k=$((k + 1))
  echo "fuzz_$harness:"
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added|capi_fuzz: .* calls" "$log" || true
done
exit $status
