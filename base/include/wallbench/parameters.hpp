#pragma once
// Declared plugin parameters and the values a scenario sets for them.
// A plugin declares every tunable constant (name, default, unit, description); the host fills in
// defaults, rejects unknown names (listing the known ones) and wrong types, before the plugin sees them.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wallbench/errors.hpp"

namespace wallbench {

struct ParameterSpec {
  std::string name;
  nlohmann::json default_value;  // number, string or bool; the type is the parameter's type
  std::string unit;              // "m", "m/s", "1", "m²/s²", ...
  std::string description;       // meaning, and the source of the default
};

class ParameterSet {
 public:
  ParameterSet() = default;
  // Resolves `given` (a JSON object, may be null) against `specs`. `where` names the JSON location
  // (e.g. "scenario.json: /boundary/params") for messages. Throws InputError.
  static ParameterSet resolve(const std::vector<ParameterSpec>& specs, const nlohmann::json& given, const std::string& where);
  // Defaults only (tests, `wallbench plugins`).
  static ParameterSet defaults(const std::vector<ParameterSpec>& specs) { return resolve(specs, nullptr, "defaults"); }

  double number(const std::string& name) const;
  int integer(const std::string& name) const;
  bool flag(const std::string& name) const;
  std::string text(const std::string& name) const;
  // Throws InputError naming the parameter when a value is outside [lo, hi].
  double number_in(const std::string& name, double lo, double hi) const;
  // A string parameter that must be one of `choices`.
  std::string choice(const std::string& name, const std::vector<std::string>& choices) const;
  const nlohmann::json& values() const { return values_; }
  const std::string& where() const { return where_; }

 private:
  const nlohmann::json& at(const std::string& name) const;
  nlohmann::json values_ = nlohmann::json::object();
  std::string where_;
};

}  // namespace wallbench
