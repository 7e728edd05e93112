#pragma once
// series.csv (docs/metrics.md): a row every time.series_interval, at the end, and at a stop; the
// rows are kept in memory too, for the summary sections that are judged on the whole record.
#include <memory>
#include <vector>

#include "run_observer.hpp"
#include "run_series.hpp"

namespace wallbench {

class SeriesObserver : public RunObserver {
 public:
  void start(const RunContext& c) override;
  void resume(const RunContext& c, const nlohmann::json& run_state) override;
  void step(const RunContext& c) override;
  void stop(const RunContext& c) override { record(c); }
  void save(nlohmann::json& run_state) const override;
  const std::vector<SeriesRow>& rows() const { return rows_; }

 private:
  void record(const RunContext& c);
  std::vector<SeriesRow> rows_;
  std::unique_ptr<SeriesWriter> writer_;
  double next_ = 0.0;  // when the next row is due
};

}  // namespace wallbench
