#pragma once
// `--sweep KEY=v1,v2,...` (docs/compare.md "Sweeps"): the values are JSON when they parse as JSON
// (numbers, true, null), else strings, as for --set. Which plugins a key applies to:
//   boundary.params_by_plugin.P.X   only P (X must be one of P's parameters)
//   boundary.params.X               every plugin of the comparison that declares a parameter X
//   any other scenario key          every plugin
// A plugin a key does not apply to runs once for the key, not once per value.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare_options.hpp"
#include "wallbench/driver/cases.hpp"
#include "wallbench/plugin_api.hpp"

namespace wallbench::driver {

struct Sweep {
  std::string text;       // as given, for messages
  std::string key, name;  // name: the column header (the parameter name for plugin keys)
  std::vector<nlohmann::json> values;
  std::string only_plugin;  // params_by_plugin.P.X
  std::string param;        // boundary.params.X: the parameter
};

// Every --sweep of `o`, checked against each other and against --set (InputError naming the
// --sweep). Two keys whose short names coincide both show the whole key.
std::vector<Sweep> parse_sweeps(const CompareOptions& o);

// A value as --set takes it: a string as it is, anything else as JSON text.
std::string value_text(const nlohmann::json& v);

// A plugin parameter that is a whole sub-object (e.g. "layers.count") is not split: the first
// component is the parameter's name.
std::string parameter_root(const std::string& p);

bool declares_parameter(const PluginInfo& plugin, const std::string& param);

bool sweep_applies(const Sweep& s, const PluginInfo& plugin);

// Per plugin, every combination of the values of the sweeps that apply to it (in --sweep order);
// one empty combination when none applies.
std::vector<std::vector<SweepValue>> sweep_combinations(const std::vector<Sweep>& sweeps, const PluginInfo& plugin);

// The folder of a case: the boundary, then its sweep values (characters a folder name should not
// hold replaced by '_').
std::string case_folder(const std::string& boundary, const std::vector<SweepValue>& combo);

}  // namespace wallbench::driver
