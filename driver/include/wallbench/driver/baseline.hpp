#pragma once
// The CI gate: a committed baseline (JSON a person can read and edit) holds, per plugin, the expected
// status and, per figure, the band it must stay in ({"min", "max"}: two-sided, so a figure moving
// far "the good way" fails too; penetration counts have a max only); `--baseline` compares the
// current rows with it, `--junit` reports every plugin x check as one JUnit test case (a failure
// names the check, the figure, the value and the band), `--write-baseline` writes a new baseline
// from the current rows with the margin rule written into the file (docs/compare.md).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wallbench/driver/cases.hpp"

namespace wallbench::driver {

struct Check {
  std::string plugin;
  std::string name;  // "status", "escaped_total", "energy_residual_rel", ...
  bool passed = true;
  bool skipped = false;
  std::string message;   // what was measured against what
  double seconds = 0.0;  // the case's wall time (reported on its first check)
};

// Reads and validates a baseline file; throws InputError (unknown keys, wrong types, a band with
// min > max, a figure that no longer exists: the message names its replacement).
nlohmann::json load_baseline(const std::filesystem::path& file);

// Checks every finished case against the baseline. `all_selected`: the comparison ran every
// discovered plugin, so a plugin named in the baseline but absent from the run is a failure
// (it disappeared) rather than a skip.
std::vector<Check> check_against_baseline(const nlohmann::json& baseline, const std::vector<CaseResult>& results, bool all_selected);

// Without a baseline, --junit still reports whether each case ran to a good status.
std::vector<Check> status_only_checks(const std::vector<CaseResult>& results);

// JUnit <properties> of a test case, by Check::plugin: the sweep values of its row.
using JunitProperties = std::map<std::string, std::vector<std::pair<std::string, std::string>>>;
// The sweep values of every row, keyed as the checks name their plugin (with the scenario in a study).
JunitProperties junit_properties(const std::vector<CaseResult>& results, bool with_scenario);

void write_junit(const std::filesystem::path& file, const std::string& suite, const std::vector<Check>& checks,
                 const JunitProperties& properties = {});

// Writes (or updates: entries of plugins not in `results` are kept) a baseline from `results`.
void write_baseline(const std::filesystem::path& file, const std::string& scenario, const std::string& command,
                    const std::vector<CaseResult>& results);

}  // namespace wallbench::driver
