#!/usr/bin/env bash
# Runs ctest in an ASan + UBSan tree (CMake preset asan, WALLBENCH_SANITIZE=ON) and fails on any
# sanitizer report from any process: a test executable, or a `wallbench run` child of `compare`
# whose exit status the driver turns into a row and whose stderr a test may never print.
# Called by `make test-asan` (and so by .ci/run); docs/testing.md "Sanitizers and fuzzing".
#
#   test-sanitized.sh [BUILD_DIR] [LABEL_REGEX] [JOBS]
#
# Defaults: build-asan, the unit, cli and conformance suites, nproc jobs.
set -euo pipefail
build=${1:-build-asan}
labels=${2:-'^(unit|cli|conformance)$'}
jobs=${3:-$(nproc)}
if [ ! -f "$build/CTestTestfile.cmake" ]; then
  echo "test-sanitized: $build is not a configured build tree (cmake --preset asan && cmake --build --preset asan)" >&2
  exit 2
fi
reports=$(cd "$build" && pwd)/sanitizer-reports
rm -rf "$reports"
mkdir -p "$reports"
# log_path: every instrumented process writes its report to $reports/<tool>.<exe>.<pid>, so a report
# from a child is seen even when its parent keeps the child's stderr to itself. A caller's further
# options come after ours and win. Leak checking stays on (the default): a leak fails the run too.
export ASAN_OPTIONS="log_path=$reports/asan:log_exe_name=1:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="log_path=$reports/ubsan:log_exe_name=1:print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="log_path=$reports/lsan:log_exe_name=1${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

status=0
ctest --test-dir "$build" -L "$labels" -j "$jobs" --output-on-failure || status=$?

shopt -s nullglob
found=("$reports"/*)
if [ ${#found[@]} -gt 0 ]; then
  echo "test-sanitized: ${#found[@]} sanitizer report(s) in $reports:" >&2
  for f in "${found[@]}"; do
    echo "==== $f" >&2
    cat "$f" >&2
  done
  exit 1
fi
if [ "$status" -ne 0 ]; then
  echo "test-sanitized: ctest failed (exit $status) without a sanitizer report" >&2
  exit "$status"
fi
echo "test-sanitized: all tests passed, no sanitizer report"
