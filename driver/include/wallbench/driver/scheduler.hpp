#pragma once
// Runs cases as child processes of this executable (`/proc/self/exe run ...`), `jobs` at a time.
// Each child gets its own process group, its stdout+stderr in <out_dir>/log.txt and a wall-clock
// limit. A child that crashes, hangs or diverges only affects its own row. SIGINT/SIGTERM to the
// driver stops every child (SIGTERM, then SIGKILL after a grace period) and returns the finished
// results; the unfinished ones come back with status "interrupted".
#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "wallbench/driver/cases.hpp"

namespace wallbench::driver {

// The path of the running executable (readlink /proc/self/exe).
std::string self_executable();

// Set in each child's environment to the driver's pid; `wallbench run` then arranges to be killed
// when the driver dies (prctl PR_SET_PDEATHSIG).
inline constexpr const char* kDriverPidVariable = "WALLBENCH_DRIVER_PID";

// Set by the driver's SIGINT/SIGTERM handler; 0 while running normally.
extern volatile std::sig_atomic_t g_stop_signal;

// Installs SIGINT/SIGTERM handlers that set g_stop_signal (restored by the destructor).
class StopSignalGuard {
 public:
  StopSignalGuard();
  ~StopSignalGuard();
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

using ProgressFn = std::function<void(const CaseResult&, std::size_t done, std::size_t total)>;

class LocalProcessScheduler {
 public:
  LocalProcessScheduler(std::string executable, int jobs) : exe_(std::move(executable)), jobs_(jobs) {}
  // Results are in the order of `cases`.
  std::vector<CaseResult> run(const std::vector<CaseSpec>& cases, const ProgressFn& progress = {});

 private:
  std::string exe_;
  int jobs_;
};

// Runs `exe args...` to completion, capturing stdout; stderr is captured too. Returns the exit
// status as from waitpid. Used for `wallbench plugins --json` and the plot script.
struct CapturedRun {
  int exit_code = -1;      // -1 when it could not start or was killed
  std::string out, err;
};
CapturedRun run_capture(const std::string& exe, const std::vector<std::string>& args);

}  // namespace wallbench::driver
