#include "run_loop.hpp"

#include <chrono>
#include <cstdio>
#include <exception>

namespace wallbench {
using nlohmann::json;

namespace {

void progress(const Simulation& sim, double wall_seconds, double end) {
  const double frac = sim.time() / end;
  const double eta = frac > 0 ? wall_seconds * (1.0 - frac) / frac : 0.0;
  std::fprintf(stderr, "\r  t = %.4f / %.4f s  step %lld  dt = %.2e s  outside %lld  escaped %lld  elapsed %.0f s  ETA %.0f s   ",
               sim.time(), end, static_cast<long long>(sim.steps()), sim.dt(), static_cast<long long>(sim.penetration().outside_now),
               static_cast<long long>(sim.penetration().escaped_total), wall_seconds, eta);
  std::fflush(stderr);
}

// A settle phase that diverged leaves nothing to run: the run is over before its first step.
void judge_settle(const Simulation& sim, RunOutcome& outcome) {
  if (!sim.settle_report().diverged) return;
  outcome.status = "diverged";
  outcome.message = (sim.divergence().reason.empty() ? std::string("the state became non-finite") : sim.divergence().reason) +
                    " in the settle phase before release, at settle step " + std::to_string(sim.settle_report().steps) +
                    ", t = " + std::to_string(sim.settle_report().duration) +
                    " s (the wall treatment cannot hold this fluid at rest; docs/core.md \"Fair start\")";
}

std::string divergence_message(const Simulation& sim) {
  std::string ids;
  for (auto id : sim.divergence().particle_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  return sim.divergence().reason + " at step " + std::to_string(sim.steps()) + ", t = " + std::to_string(sim.time()) +
         " s; particle ids: " + (ids.empty() ? "none" : ids);
}

}  // namespace

void RunLoop::start() {
  for (auto& o : observers_) o->start(context_);
}

void RunLoop::resume(const json& run_state) {
  for (auto& o : observers_) o->resume(context_, run_state);
}

RunOutcome RunLoop::run(double settle_seconds) {
  Simulation& sim = context_.sim;
  const auto& T = context_.scenario.time;
  RunOutcome outcome;
  outcome.settle_seconds = settle_seconds;
  outcome.first_step = sim.steps();
  judge_settle(sim, outcome);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  double last_progress = 0.0;
  try {
    while (outcome.ok() && before_end(context_) && sim.steps() < T.max_steps) {
      if (!sim.advance()) {
        outcome.status = "diverged";
        outcome.message = divergence_message(sim);
        break;
      }
      for (auto& o : observers_) o->step(context_);
      if (!quiet_ && elapsed() - last_progress > 1.0) {
        last_progress = elapsed();
        progress(sim, last_progress, T.end);
      }
    }
    if (outcome.ok() && before_end(context_)) {
      outcome.status = "failed";
      outcome.message = "stopped at time.max_steps = " + std::to_string(T.max_steps) + " before time.end";
    }
  } catch (const std::exception& e) {
    outcome.status = "failed";
    outcome.message = std::string("error during the run: ") + e.what();
  }
  outcome.wall_seconds = elapsed();
  if (!quiet_) {
    progress(sim, outcome.wall_seconds, T.end);
    std::fprintf(stderr, "\n");
  }
  if (!outcome.ok()) {
    for (auto& o : observers_) o->stop(context_);
    std::fprintf(stderr, "wallbench: run %s: %s\n", outcome.status.c_str(), outcome.message.c_str());
  }
  return outcome;
}

void RunLoop::finish() {
  for (auto& o : observers_) o->finish(context_);
}

void RunLoop::save(json& run_state) const {
  for (const auto& o : observers_) o->save(run_state);
}

json RunLoop::summary(const RunOutcome& outcome) const {
  json summary = json::object();
  for (const auto& o : observers_) o->summarise(context_, outcome, summary);
  return summary;
}

}  // namespace wallbench
