# Included by ctest after the tests gtest_discover_tests found (TEST_INCLUDE_FILES, tests/CMakeLists.txt):
# adds the label `long` to the tests that run whole cases several times over to compare them
# (resume against uninterrupted, one thread against two, a killed compare against a fresh one).
# `make test` leaves them out and `make test-long` runs them (CI runs both); the sanitizer run leaves them out (scripts/test-sanitized.sh,
# WALLBENCH_SANITIZE_LONG=1 keeps them): under ASan each takes minutes, and every code path they
# reach — checkpoint writing and reading, the threaded loops, compare's scheduler — is also reached
# by the shorter tests of the same suites. Also the bounds on a recorded weakness measured with the
# release build (MdbcInclinedWalls: a chaotic largest speed, whose value depends on the build's
# floating-point code, not only on the source), and the standing-wave check of the conformance
# suite (minutes per plugin under ASan, and its escape counts are as chaotic, differing between the
# release and the ASan build: docs/testing.md "Where the tests' figures come from"; the correction and the fit it runs are reached under ASan by
# tests/unit/test_conservation.cpp and test_standing_wave.cpp); and its moving-wall checks (whole tank
# cases per plugin, up to 10 s simulated: the moving-wall code they reach — placement, carried wall
# particles, the container frame, loads, surface probes — runs under ASan in
# tests/unit/test_moving_walls_api.cpp and tests/cli/test_moving_walls.cpp). `ctest -L long -N` lists them.
# Matched by name: a renamed test loses the label, which makes the sanitizer run slower, not weaker.
set(_wallbench_long_tests
  "^StatefulPlugins/CheckpointResume\\."
  "^CheckpointResume\\.ARunKilledAtARandomMoment"
  "^CompareResume\\."
  "^Plugins/Determinism\\."
  "^MdbcInclinedWalls\\."
  "^Plugins/Conformance\\.StandingWave/"
  "^Plugins/Conformance\\.(TranslatingTank|AcceleratingTank|OscillatingTank|RotatingTank|PistonStroke)/")
foreach(_suite IN ITEMS cli conformance unit)
  foreach(_test IN LISTS wallbench_${_suite}_tests_TESTS)
    foreach(_pattern IN LISTS _wallbench_long_tests)
      if(_test MATCHES "${_pattern}")
        # set_tests_properties replaces the labels: keep the suite's own.
        set_tests_properties("${_test}" PROPERTIES LABELS "${_suite};long")
        break()
      endif()
    endforeach()
  endforeach()
endforeach()
