#pragma once
// Strict reading of a JSON object: every key read is "known"; finish() rejects the rest, naming
// them and the known ones. Each value read (or its default) is copied into `resolved()`, which
// becomes the scenario with defaults filled in (run.json).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wallbench/errors.hpp"

namespace wallbench {

class JsonReader {
 public:
  // `where` is "file.json: /path/to/object".
  JsonReader(const nlohmann::json& object, std::string where);

  double number(const std::string& key, double default_value);
  double required_number(const std::string& key);
  double positive(const std::string& key, double default_value);  // > 0
  double required_positive(const std::string& key);
  // A number in the admissible range [lo, hi] (docs/scenario.md); outside it, an InputError that
  // names the range, the unit and `fix`.
  double in_range(const std::string& key, double default_value, double lo, double hi, const std::string& unit, const std::string& fix);
  int integer(const std::string& key, int default_value);
  bool boolean(const std::string& key, bool default_value);
  std::string text(const std::string& key, const std::string& default_value);
  std::string choice(const std::string& key, const std::string& default_value, const std::vector<std::string>& choices);
  std::vector<double> numbers(const std::string& key, std::size_t count, const std::vector<double>& default_value);
  // Raw access for nested objects/arrays: marks the key known and returns it (null if absent).
  const nlohmann::json& raw(const std::string& key);
  bool has(const std::string& key) const { return object_.contains(key); }
  // Where a key lives, for messages.
  std::string path(const std::string& key) const { return where_ + "/" + key; }
  const std::string& where() const { return where_; }
  // Store a resolved value for a key read through raw().
  void set_resolved(const std::string& key, nlohmann::json value) { resolved_[key] = std::move(value); }
  // Throws InputError for keys that were never read.
  void finish();
  const nlohmann::json& resolved() const { return resolved_; }

 private:
  const nlohmann::json* find(const std::string& key);
  const nlohmann::json& object_;
  std::string where_;
  std::vector<std::string> known_;
  nlohmann::json resolved_ = nlohmann::json::object();
};

}  // namespace wallbench
