#include "probe_observer.hpp"

#include <iomanip>
#include <sstream>

#include "tank_frame.hpp"
#include "wallbench/atomic_file.hpp"

namespace wallbench {
using nlohmann::json;

ProbeObserver::ProbeObserver(const Scenario& scenario) {
  for (const auto& p : scenario.probes) sensors_.emplace_back(p.sample_rate_hz);
}

void ProbeObserver::read(const RunContext& c) {
  if (c.scenario.probes.empty()) return;  // no container frame to build
  const TankFrame tank(c.sim);
  for (std::size_t k = 0; k < c.scenario.probes.size(); ++k)
    sensors_[k].add(c.sim.time(), sensor_reading(c.sim, tank, c.scenario.probes[k]));
}

void ProbeObserver::resume(const RunContext&, const json& r) {
  for (std::size_t k = 0; k < sensors_.size(); ++k) sensors_[k].restore(r.at("sensors").at(k));
}

void ProbeObserver::save(json& run_state) const {
  json sensors = json::array();
  for (const auto& s : sensors_) sensors.push_back(s.state());
  run_state["sensors"] = sensors;
}

void ProbeObserver::finish(const RunContext& c) {
  for (std::size_t k = 0; k < c.scenario.probes.size(); ++k) {
    const auto& probe = c.scenario.probes[k];
    write_file_atomically(c.out / ("probe_" + probe.name + ".csv"), probe_csv(probe, sensors_[k].samples()));
  }
}

std::string probe_csv(const ProbeSpec& probe, const std::vector<SensorSample>& samples) {
  std::ostringstream csv;
  csv << "# probe " << probe.name << ": face average sampled at "
      << (probe.sample_rate_hz > 0 ? std::to_string(probe.sample_rate_hz) + " Hz (box-car mean over each window)"
                                   : std::string("every time step"))
      << "\nt,p\n"
      << std::setprecision(12);
  for (const auto& smp : samples) csv << smp.t << ',' << smp.value << '\n';
  return csv.str();
}

}  // namespace wallbench
