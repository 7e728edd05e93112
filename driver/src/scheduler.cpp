// Child-process scheduler of `wallbench compare` (see scheduler.hpp for the contract).
#include "wallbench/driver/scheduler.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <algorithm>
#include <map>
#include <thread>

extern char** environ;

namespace wallbench::driver {

volatile std::sig_atomic_t g_stop_signal = 0;

namespace {

void on_stop_signal(int sig) { g_stop_signal = sig; }

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<char*> make_argv(const std::string& exe, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return argv;
}

// Attributes shared by every child: default SIGINT/SIGTERM/SIGPIPE dispositions, empty signal
// mask and, for cases, a process group of its own, so a terminal Ctrl-C reaches only the driver
// (which then stops the children deliberately) and a kill reaches any grandchildren too.
struct SpawnAttr {
  posix_spawnattr_t attr;
  explicit SpawnAttr(bool own_group) {
    posix_spawnattr_init(&attr);
    sigset_t def, mask;
    sigemptyset(&def);
    sigaddset(&def, SIGINT);
    sigaddset(&def, SIGTERM);
    sigaddset(&def, SIGPIPE);
    sigemptyset(&mask);
    posix_spawnattr_setsigdefault(&attr, &def);
    posix_spawnattr_setsigmask(&attr, &mask);
    short flags = POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK;
    if (own_group) {
      posix_spawnattr_setpgroup(&attr, 0);
      flags |= POSIX_SPAWN_SETPGROUP;
    }
    posix_spawnattr_setflags(&attr, flags);
  }
  ~SpawnAttr() { posix_spawnattr_destroy(&attr); }
};

// The last non-empty line of a log, for the row's note.
std::string last_log_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    auto end = line.find_last_not_of(" \t\r\n");
    if (end == std::string::npos) continue;
    // progress lines may use carriage returns: keep the last segment
    auto cr = line.rfind('\r', end);
    last = line.substr(cr == std::string::npos ? 0 : cr + 1, end + 1 - (cr == std::string::npos ? 0 : cr + 1));
  }
  if (last.size() > 200) last = last.substr(0, 197) + "...";
  return last;
}

nlohmann::json read_summary(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

struct Running {
  std::size_t index;
  pid_t pid;
  Clock::time_point start;
  bool timed_out = false;
  bool stopping = false;  // SIGTERM sent (timeout or interrupt)
  Clock::time_point term_sent;
};

constexpr double kGraceSeconds = 3.0;  // between SIGTERM and SIGKILL

// Turns the way a child ended into the row's status.
void classify(CaseResult& r, int wstatus, bool timed_out) {
  const auto log = r.spec.out_dir / "log.txt";
  r.summary = read_summary(r.spec.out_dir);
  const std::string run_status = r.summary.is_object() && r.summary.contains("status") && r.summary["status"].is_string()
                                     ? r.summary["status"].get<std::string>()
                                     : "";
  // The run's own explanation (e.g. "diverged at t = ...: density out of range") beats the log tail.
  const std::string run_message = r.summary.is_object() && r.summary.contains("message") && r.summary["message"].is_string()
                                      ? r.summary["message"].get<std::string>()
                                      : "";
  auto why = [&]() { return run_message.empty() ? last_log_line(log) : run_message; };
  if (WIFSIGNALED(wstatus)) r.signal = WTERMSIG(wstatus);
  if (WIFEXITED(wstatus)) r.exit_code = WEXITSTATUS(wstatus);

  if (timed_out) {
    r.status = "timeout";
    r.note = "killed after " + std::to_string(static_cast<long>(r.spec.timeout_s)) + " s (--case-timeout)";
    return;
  }
  if (WIFSIGNALED(wstatus)) {
    r.status = "crashed";
    r.note = std::string("killed by signal ") + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")";
    std::string last = last_log_line(log);
    if (!last.empty()) r.note += ": " + last;
    return;
  }
  switch (r.exit_code) {
    case 0:
      if (r.summary.is_null()) {
        r.status = "failed";
        r.note = "exit 0 but no readable summary.json";
      } else {
        r.status = run_status.empty() ? "ok" : run_status;
        r.note = run_message;
      }
      return;
    case 5:  // reached its end time with a broken energy ledger (kExitUnbalanced)
      r.status = run_status == "unbalanced" ? run_status : "failed";
      r.note = run_status == "unbalanced" ? run_message : "exit 5 without an unbalanced summary: " + why();
      return;
    case 3:
      r.status = "diverged";
      if (run_status == "crashed" || run_status == "failed") r.status = run_status;
      r.note = why();
      return;
    case 2:
      if (run_status == "unsupported") {  // the plugin refused the container up front
        r.status = "unsupported";
        r.note = run_message;
        return;
      }
      [[fallthrough]];
    default:
      r.status = (run_status == "crashed" || run_status == "diverged") ? run_status : "failed";
      r.note = "exit " + std::to_string(r.exit_code) + ": " + why();
      return;
  }
}

}  // namespace

int status_severity(const std::string& s) {
  if (s == "ok") return 0;
  if (s == "unbalanced") return 1;
  if (s == "diverged") return 2;
  if (s == "timeout") return 3;
  if (s == "crashed" || s == "failed") return 4;
  return 5;  // interrupted / unsupported / unknown: never acceptable to an "ok"..."failed" baseline
}

std::string self_executable() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}

StopSignalGuard::StopSignalGuard() {
  g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: let sleeps return early
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopSignalGuard::~StopSignalGuard() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

namespace {

void signal_job(const Running& job, int sig) {
  if (::kill(-job.pid, sig) != 0) ::kill(job.pid, sig);
}

// One call of LocalProcessScheduler::run: the queue (longest first), the children running now, the
// remote slots, and every case's result. Each turn of the loop hands out cases, collects what
// ended, and enforces the time limits; nothing in it blocks, so a stop signal is seen at once.
class Dispatch {
 public:
  Dispatch(const std::string& exe, int jobs, const std::vector<CaseSpec>& cases, const ProgressFn& progress, RemoteSlots* remote)
      : exe_(exe), jobs_(std::max(1, jobs)), cases_(cases), progress_(progress), remote_(remote), results_(cases.size()) {
    for (std::size_t i = 0; i < cases.size(); ++i) results_[i].spec = cases[i];
    // Longest first (particle-steps estimate), so the last case to finish is not a long one started
    // late; equal estimates keep their order.
    order_.resize(cases.size());
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return cases[a].estimate > cases[b].estimate; });
  }

  std::vector<CaseResult> run(const std::function<void()>& tick) {
    while (next_ < cases_.size() || !running_.empty() || (remote_ && remote_->busy() > 0)) {
      if (tick) tick();
      if (g_stop_signal && stop_everything()) break;
      hand_out();
      if (remote_) collect_remote();
      if (reap_one()) continue;
      enforce_time_limits();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return std::move(results_);
  }

 private:
  void report(const CaseResult& r) {
    ++done_;
    if (progress_ && r.finished()) progress_(r, done_, cases_.size());
  }

  // SIGTERM to every child now, SIGKILL for whoever is left after the grace period (enforce_time_limits).
  // True when only unanswering remote slots are left: their cases stay "interrupted".
  bool stop_everything() {
    for (auto& [pid, job] : running_) {
      if (!job.stopping) {
        signal_job(job, SIGTERM);
        job.stopping = true;
        job.term_sent = Clock::now();
      }
    }
    next_ = cases_.size();  // start nothing more; their results stay "interrupted"
    if (remote_ && !remote_interrupted_) {
      remote_->interrupt();
      remote_interrupted_ = true;
      stop_seen_ = Clock::now();
    }
    return remote_ && running_.empty() && seconds_since(stop_seen_) > 3 * kGraceSeconds;
  }

  // The remote slots first: the longest cases go to the ranks that do nothing else.
  void hand_out() {
    if (remote_)
      while (!g_stop_signal && next_ < cases_.size() && remote_->offer(order_[next_], cases_[order_[next_]])) ++next_;
    while (!g_stop_signal && next_ < cases_.size() && static_cast<int>(running_.size()) < jobs_) start(order_[next_++]);
  }

  void collect_remote() {
    for (auto& [i, r] : remote_->collect()) {
      if (i >= results_.size()) continue;
      r.spec = results_[i].spec;
      // The figures do not travel: the rank wrote them into the case's folder (a shared file system).
      if (r.finished()) r.summary = read_summary(r.spec.out_dir);
      results_[i] = std::move(r);
      report(results_[i]);
    }
    if (next_ >= cases_.size()) remote_->release_idle();  // idempotent: each idle slot is told once
  }

  void start(std::size_t i) {
    CaseResult& r = results_[i];
    std::error_code ec;
    if (!r.spec.resume) std::filesystem::remove_all(r.spec.out_dir, ec);  // no stale summary from an earlier compare
    std::filesystem::create_directories(r.spec.out_dir, ec);
    const std::string log = (r.spec.out_dir / "log.txt").string();
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    SpawnAttr attr(true);
    auto argv = make_argv(exe_, r.spec.run_args);
    pid_t pid = -1;
    int rc = posix_spawn(&pid, exe_.c_str(), &fa, &attr.attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
      r.status = "failed";
      r.note = std::string("could not start ") + exe_ + ": " + std::strerror(rc);
      report(r);
      return;
    }
    Running job{};
    job.index = i;
    job.pid = pid;
    job.start = Clock::now();
    running_.emplace(pid, job);
  }

  // A child that ended: its result; true when there was one (the loop then looks again at once).
  bool reap_one() {
    int wstatus = 0;
    const pid_t pid = ::waitpid(-1, &wstatus, WNOHANG);
    if (pid > 0) {
      auto it = running_.find(pid);
      if (it != running_.end()) {
        finish(it->second, wstatus);
        running_.erase(it);
      }
      return true;
    }
    if (pid < 0 && errno == ECHILD && !running_.empty()) running_.clear();  // should not happen
    return false;
  }

  void finish(const Running& job, int wstatus) {
    CaseResult& r = results_[job.index];
    r.elapsed_s = seconds_since(job.start);
    if (g_stop_signal && job.stopping && !job.timed_out) {
      r.status = "interrupted";
      r.note = "stopped by signal " + std::to_string(static_cast<int>(g_stop_signal));
    } else {
      classify(r, wstatus, job.timed_out);
    }
    report(r);
  }

  // --case-timeout: SIGTERM when a case's time is up; SIGKILL when a stopped child outlives the grace.
  void enforce_time_limits() {
    for (auto& [p, job] : running_) {
      const double limit = results_[job.index].spec.timeout_s;
      if (!job.stopping && limit > 0 && seconds_since(job.start) > limit) {
        job.timed_out = true;
        job.stopping = true;
        job.term_sent = Clock::now();
        signal_job(job, SIGTERM);
      } else if (job.stopping && seconds_since(job.term_sent) > kGraceSeconds) {
        signal_job(job, SIGKILL);
      }
    }
  }

  const std::string& exe_;
  const int jobs_;
  const std::vector<CaseSpec>& cases_;
  const ProgressFn& progress_;
  RemoteSlots* remote_;
  std::vector<CaseResult> results_;
  std::vector<std::size_t> order_;
  std::map<pid_t, Running> running_;
  std::size_t next_ = 0, done_ = 0;
  bool remote_interrupted_ = false;
  Clock::time_point stop_seen_{};
};

}  // namespace

std::vector<CaseResult> LocalProcessScheduler::run(const std::vector<CaseSpec>& cases, const ProgressFn& progress, RemoteSlots* remote,
                                                   const std::function<void()>& tick) {
  // The children die with the driver, even a SIGKILLed one (`wallbench run` asks the kernel for
  // it when it sees this variable): a lost job leaves no orphan writing into the folder that
  // `compare --resume` picks up.
  ::setenv(kDriverPidVariable, std::to_string(::getpid()).c_str(), 1);
  return Dispatch(exe_, jobs_, cases, progress, remote).run(tick);
}

CapturedRun run_capture(const std::string& exe, const std::vector<std::string>& args) {
  CapturedRun out;
  int po[2], pe[2];
  if (pipe2(po, O_CLOEXEC) != 0) return out;
  if (pipe2(pe, O_CLOEXEC) != 0) {
    close(po[0]);
    close(po[1]);
    return out;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, po[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa, pe[1], STDERR_FILENO);
  SpawnAttr attr(false);
  auto argv = make_argv(exe, args);
  pid_t pid = -1;
  int rc = posix_spawn(&pid, exe.c_str(), &fa, &attr.attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(po[1]);
  close(pe[1]);
  if (rc != 0) {
    close(po[0]);
    close(pe[0]);
    out.err = std::string("could not start ") + exe + ": " + std::strerror(rc);
    return out;
  }
  pollfd fds[2] = {{po[0], POLLIN, 0}, {pe[0], POLLIN, 0}};
  std::string* sinks[2] = {&out.out, &out.err};
  int open_fds = 2;
  char buf[4096];
  while (open_fds > 0) {
    if (::poll(fds, 2, 200) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      ssize_t n = ::read(fds[k].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[k]->append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) close(f.fd);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {}
  out.exit_code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  return out;
}

}  // namespace wallbench::driver
