#!/usr/bin/env bash
# Builds the libFuzzer target over the scenario reader (scenario_fuzzer.cpp) in a clang tree of its
# own and runs it for a bounded time: ctest's fuzz.scenario_parser (label fuzz) in the release tree,
# whose GCC build cannot link libFuzzer. docs/testing.md "Sanitizers and fuzzing".
#
#   run_scenario_fuzzer.sh SOURCE_DIR FUZZ_BUILD_DIR [SECONDS] [extra libFuzzer arguments...]
#
# The clang tree builds only the fuzzer and what it links (core, geometry), instrumented; later
# runs rebuild incrementally. New inputs that reach new code go to FUZZ_BUILD_DIR/corpus (kept
# between runs, so coverage accumulates), never to the seeds in tests/fuzz/corpus.
# Exit status: 0 no finding; 77 clang is not installed (ctest shows the test as skipped); otherwise
# the fuzzer's (or the build's) failure, with the reproducer in FUZZ_BUILD_DIR/artifacts/ and the
# stack trace in the output. Replay one: FUZZ_BUILD_DIR/bin/wallbench_scenario_fuzzer FILE
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 SOURCE_DIR FUZZ_BUILD_DIR [SECONDS] [libFuzzer arguments...]" >&2
  exit 2
fi
src=$(cd "$1" && pwd)
build=$2
seconds=${3:-60}
shift $(( $# < 3 ? $# : 3 ))

cxx=
for candidate in clang++-14 clang++; do
  if command -v "$candidate" >/dev/null 2>&1; then cxx=$(command -v "$candidate"); break; fi
done
if [ -z "$cxx" ]; then
  echo "fuzz: SKIPPED: no clang++ on PATH (libFuzzer needs clang; scripts/install-deps.sh installs clang-14)"
  exit 77
fi

mkdir -p "$build"
# -O1 -g with assertions on (CGAL's included): a failed assertion is a finding too.
if ! cmake -S "$src" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DWALLBENCH_FUZZ=ON -DWALLBENCH_BUILD_TESTS=OFF \
     >"$build/configure.log" 2>&1; then
  cat "$build/configure.log"
  echo "fuzz: configuring the clang tree $build failed (log above)" >&2
  exit 1
fi
# Two jobs at most: under `make test` the other tests share the machine.
cmake --build "$build" --target wallbench_scenario_fuzzer -j "${WALLBENCH_FUZZ_BUILD_JOBS:-2}"

mkdir -p "$build/corpus" "$build/artifacts"
# Keep a caller's settings; otherwise a UBSan report prints its stack (it aborts either way: the tree
# is built with -fno-sanitize-recover).
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
echo "fuzz: $build/bin/wallbench_scenario_fuzzer for ${seconds} s"
# -timeout: a scenario is read in milliseconds, so 10 s on one input is a hang. -max_len: the
# compact seeds are below 2 kB; room to grow, not so much that mutations drown in bulk.
exec "$build/bin/wallbench_scenario_fuzzer" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
  -dict="$src/tests/fuzz/scenario.dict" -artifact_prefix="$build/artifacts/" -print_final_stats=1 \
  "$@" "$build/corpus" "$src/tests/fuzz/corpus"
