#pragma once
// The records a compare keeps in its output folder so that `compare --resume DIR` can pick it up:
// DIR/study.json (what was asked) and DIR/<case>/case.json (each finished case's verdict).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "compare_options.hpp"
#include "wallbench/driver/cases.hpp"

namespace wallbench::driver {

// DIR/study.json's content for these options.
nlohmann::json study_of(const CompareOptions& o);

// Writes DIR/study.json (through a temporary file: a study killed while writing keeps the old one).
void write_study_file(const std::filesystem::path& dir, const CompareOptions& o);

// The options of the study in given.resume, with what may change on resuming taken from `given`.
// Throws InputError when DIR holds no study, or `given` redefines the cases.
CompareOptions resumed_options(const CompareOptions& given);

// True when the case's record says it finished with a result (which is then read into r).
bool reuse_finished_case(CaseResult& r);

// True when the run folder holds a checkpoint to continue from.
bool has_checkpoint(const std::filesystem::path& run_dir);

}  // namespace wallbench::driver
