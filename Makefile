# The two README commands, and the sanitizer and fuzzing runs of docs/testing.md. All run the
# idempotent package set-up first.
BUILD   ?= build
PRESET  ?= release
JOBS    ?= $(shell nproc)
FUZZ_SECONDS ?= 300

.PHONY: deps build compare test test-long test-asan fuzz format clean

deps:
	@bash scripts/install-deps.sh

build: deps
	cmake --preset $(PRESET) >/dev/null
	cmake --build --preset $(PRESET) -j $(JOBS)

compare: build
	$(BUILD)/bin/wallbench compare experiments/dam_break.json --boundaries all --out results/dam_break

# OMP_WAIT_POLICY=passive: ctest runs $(JOBS) tests at once, each with up to $(JOBS) OpenMP threads,
# and threads spinning at a barrier steal the cores the others need (measured on 2 vCPUs beside a
# 2-job build: the two StatefulPlugins/CheckpointResume tests side by side 48 s spinning, 11 s
# passive). The results do not depend on how idle threads wait.
test: build
	OMP_WAIT_POLICY=passive ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE long

# The tests labelled `long` (tests/long_tests.cmake): whole cases run several times over to be
# compared (resume against uninterrupted, one thread against two, a killed compare against a fresh
# one) and the conformance suite's whole-tank checks per plugin. `.ci/run` runs them after `make test`.
test-long: build
	OMP_WAIT_POLICY=passive ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -L long

# The unit, cli and conformance suites built with ASan + UBSan (build-asan); fails on any report.
test-asan: deps
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS)
	bash scripts/test-sanitized.sh build-asan '^(unit|cli|conformance)$$' $(JOBS)

# A longer run of the scenario fuzzer than the 60 s of `make test`, in the same clang tree.
fuzz: deps
	bash tests/fuzz/run_scenario_fuzzer.sh . $(BUILD)/fuzz $(FUZZ_SECONDS)

# The house style (.clang-format) applied to every tracked C++ file; ctest style.clang_format checks it.
format: deps
	git ls-files '*.cpp' '*.hpp' | xargs clang-format-14 -i --style=file

clean:
	rm -rf $(BUILD) build-debug build-asan results
