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
  struct sigaction old_int_ {
  }, old_term_{};
};

using ProgressFn = std::function<void(const CaseResult&, std::size_t done, std::size_t total)>;

// Case slots besides this process's own children: the other MPI ranks (mpi.hpp). The scheduler
// offers them cases from the same queue and collects their results; it never blocks on them.
class RemoteSlots {
 public:
  virtual ~RemoteSlots() = default;
  // Hands case `index` to an idle remote slot; false when none is idle now.
  virtual bool offer(std::size_t index, const CaseSpec& spec) = 0;
  // The cases that ended on remote slots since the last call (index, result).
  virtual std::vector<std::pair<std::size_t, CaseResult>> collect() = 0;
  // Cases handed out and not yet collected (received results included).
  virtual std::size_t busy() const = 0;
  // The queue is empty: idle slots may go (they get no more cases).
  virtual void release_idle() = 0;
  // Stop: the busy slots stop their cases, whose results then come back as interrupted.
  virtual void interrupt() = 0;
};

class LocalProcessScheduler {
 public:
  LocalProcessScheduler(std::string executable, int jobs) : exe_(std::move(executable)), jobs_(jobs) {}
  // Results are in the order of `cases`; the cases start longest first (CaseSpec::estimate, ties
  // in the given order). `remote` (may be null) takes cases from the same queue; `tick` (may be
  // empty) is called on every turn of the loop (an MPI worker watches for rank 0's stop there).
  std::vector<CaseResult> run(const std::vector<CaseSpec>& cases, const ProgressFn& progress = {}, RemoteSlots* remote = nullptr,
                              const std::function<void()>& tick = {});

 private:
  std::string exe_;
  int jobs_;
};

// Runs `exe args...` to completion, capturing stdout; stderr is captured too. Returns the exit
// status as from waitpid. Used for the plot script.
struct CapturedRun {
  int exit_code = -1;  // -1 when it could not start or was killed
  std::string out, err;
};
CapturedRun run_capture(const std::string& exe, const std::vector<std::string>& args);

}  // namespace wallbench::driver
