#pragma once
// The checkpoints of `wallbench run` (docs/core.md "Checkpoints and resume"):
// <out>/checkpoints/step_<N>.cbor, each the whole state of the run (the Simulation's checkpoint(),
// the series rows and sensor windows so far, the output files' lengths), written atomically; the
// two newest periodic ones are kept, so a kill while one is written still leaves a whole one.
// CBOR, not JSON text: it keeps every bit of a double and NaN (a front position before the front
// forms), and writes faster (docs/core.md "Checkpoints and resume").
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "wallbench/parameters.hpp"
#include "wallbench/scenario.hpp"

namespace wallbench {

inline constexpr const char* kRunCheckpointFormat = "wallbench-run-checkpoint-1";

class CheckpointFolder {
 public:
  explicit CheckpointFolder(const std::filesystem::path& run_folder);
  // Writes step_<step>.cbor (or kept_step_<step>.cbor, exempt from rotation: time.checkpoint_at),
  // then removes all but the two newest periodic ones. Returns the file written.
  std::filesystem::path write(std::int64_t step, const nlohmann::json& state, bool keep);
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
};

// The checkpoint to resume from: `path` itself if it is a file, else the newest readable checkpoint
// of the run folder `path` (or of `path` when it is the checkpoints folder). A checkpoint that does
// not parse (cut short by a full disk) is passed over for the one before, with a warning on stderr.
// Throws InputError when there is none. `file` receives the checkpoint used.
nlohmann::json read_run_checkpoint(const std::filesystem::path& path, std::filesystem::path& file);

// The run folder a checkpoint file belongs to (<out>/checkpoints/x.cbor → <out>).
std::filesystem::path run_folder_of(const std::filesystem::path& checkpoint_file);

// A checkpoint resumes only the run that wrote it: same scenario (every resolved key), plugin and
// parameters. Throws InputError naming the first difference.
void check_checkpoint_matches(const nlohmann::json& checkpoint, const Scenario& scenario, const ParameterSet& params,
                              const std::string& plugin, const std::filesystem::path& file);

}  // namespace wallbench
