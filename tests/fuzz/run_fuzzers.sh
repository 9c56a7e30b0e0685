#!/usr/bin/env bash
# Runs each libFuzzer harness built by the fuzz preset (make fuzz) for FUZZ_SECONDS, from the
# committed corpus copied into build/fuzz/corpus, and prints each one's executions, their rate and
# (for the C API) the calls made. The library is a shared object built with clang's shared
# sanitizer runtime, which must be loaded first (LD_PRELOAD). Fails if a harness finds a crash.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${FUZZ_SECONDS:-60}
bin=build/fuzz/tests/fuzz
runtime=$(clang++ -print-file-name=libclang_rt.asan-x86_64.so)
mkdir -p build/fuzz/corpus/capi build/fuzz/corpus/snapshot
cp -n tests/fuzz/corpus/snapshot/* build/fuzz/corpus/snapshot/ 2>/dev/null || true
status=0
for harness in capi snapshot; do
  log=build/fuzz/fuzz_$harness.log
  echo "fuzz_$harness: $seconds s"
  if ! (cd build/fuzz && LD_PRELOAD="$runtime" ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
        "../../$bin/fuzz_$harness" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix=crash-$harness- \
        "corpus/$harness" > "fuzz_$harness.log" 2>&1); then
    status=1
    echo "fuzz_$harness FOUND A CRASH (build/fuzz/crash-$harness-*):"
    tail -40 "$log"
  fi
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added|capi_fuzz: .* calls" "$log" || true
done
exit $status
