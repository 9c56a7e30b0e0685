#!/usr/bin/env bash
# Runs the AddressSanitizer build of the Unity host test (its CROSSCOMPILING_EMULATOR, which ctest
# and gtest_discover_tests put in front of it). LeakSanitizer's own tracer sometimes crashes at exit
# while llvmpipe's threads wind down ("Tracer caught signal 11 ... LeakSanitizer has encountered a
# fatal error"): that is the sanitizer failing, not the test, and it is run once more. A failed test,
# a leak report, or any other error is passed on as it is.
out="$(mktemp)"
"$@" >"$out" 2>&1
rc=$?
cat "$out"
if [ $rc -ne 0 ] && grep -q "LeakSanitizer has encountered a fatal error" "$out" &&
   ! grep -q "ERROR: LeakSanitizer: detected memory leaks" "$out" && ! grep -q "\[  FAILED  \]" "$out"; then
  echo "lsan_retry: LeakSanitizer itself crashed (not the test); running once more"
  "$@"
  rc=$?
fi
rm -f "$out"
exit $rc
