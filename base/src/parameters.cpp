// Plugin parameters: defaults, unknown-name and type checks (see parameters.hpp).
#include "wallbench/parameters.hpp"

#include <cmath>
#include <sstream>

namespace wallbench {
namespace {

std::string known_names(const std::vector<ParameterSpec>& specs) {
  std::string out;
  for (const auto& s : specs) out += (out.empty() ? "" : ", ") + s.name;
  return out.empty() ? "(this plugin has no parameters)" : out;
}

std::string type_name(const nlohmann::json& v) {
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  return std::string("a ") + v.type_name();
}

}  // namespace

ParameterSet ParameterSet::resolve(const std::vector<ParameterSpec>& specs, const nlohmann::json& given, const std::string& where) {
  ParameterSet set;
  set.where_ = where;
  for (const auto& s : specs) set.values_[s.name] = s.default_value;
  if (given.is_null()) return set;
  if (!given.is_object())
    throw InputError(where, "must be an object of parameter names to values, got " + type_name(given),
                     "write \"params\": {\"name\": value, ...}");
  for (auto it = given.begin(); it != given.end(); ++it) {
    const ParameterSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == it.key()) spec = &s;
    if (!spec) throw InputError(where + "/" + it.key(), "unknown parameter '" + it.key() + "'", "known parameters: " + known_names(specs));
    const auto& d = spec->default_value;
    const auto& v = it.value();
    const bool ok = (d.is_number() && v.is_number()) || (d.is_boolean() && v.is_boolean()) || (d.is_string() && v.is_string());
    if (!ok)
      throw InputError(where + "/" + it.key(), "must be " + type_name(d) + ", got " + type_name(v),
                       "default is " + d.dump() + (spec->unit.empty() ? "" : " " + spec->unit));
    if (v.is_number() && !std::isfinite(v.get<double>()))
      throw InputError(where + "/" + it.key(), "must be finite", "give a finite number");
    set.values_[it.key()] = v;
  }
  return set;
}

const nlohmann::json& ParameterSet::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw InputError(where_, "plugin asked for undeclared parameter '" + name + "'", "declare it in the plugin's info().parameters");
  return *it;
}

double ParameterSet::number(const std::string& name) const { return at(name).get<double>(); }

int ParameterSet::integer(const std::string& name) const {
  const double v = number(name);
  if (std::floor(v) != v) throw InputError(where_ + "/" + name, "must be an integer, got " + at(name).dump(), "give a whole number");
  // Beyond int the cast is undefined: 1e300 became INT_MIN and the plugin's own check named that.
  if (!(std::abs(v) <= 2147483647.0))
    throw InputError(where_ + "/" + name, "must be an integer of ordinary size, got " + at(name).dump(),
                     "give a whole number (`wallbench plugins` shows the default)");
  return static_cast<int>(v);
}

bool ParameterSet::flag(const std::string& name) const { return at(name).get<bool>(); }

std::string ParameterSet::text(const std::string& name) const { return at(name).get<std::string>(); }

double ParameterSet::number_in(const std::string& name, double lo, double hi) const {
  const double v = number(name);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream range;
    range << "[" << lo << ", " << hi << "]";
    throw InputError(where_ + "/" + name, "value " + at(name).dump() + " is outside " + range.str(), "choose a value in " + range.str());
  }
  return v;
}

std::string ParameterSet::choice(const std::string& name, const std::vector<std::string>& choices) const {
  const std::string v = text(name);
  std::string all;
  for (const auto& c : choices) {
    if (c == v) return v;
    all += (all.empty() ? "" : ", ") + c;
  }
  throw InputError(where_ + "/" + name, "'" + v + "' is not a valid choice", "use one of: " + all);
}

}  // namespace wallbench
