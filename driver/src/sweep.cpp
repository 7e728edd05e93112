// `--sweep` parsing and the cases it makes (sweep.hpp).
#include "sweep.hpp"

#include <algorithm>
#include <cctype>

#include "wallbench/errors.hpp"

using nlohmann::json;

namespace wallbench::driver {

namespace {

const char* const kSweepFix = "write --sweep KEY=v1,v2,... e.g. --sweep boundary.params_by_plugin.lennard_jones.D=0.5,1";

std::vector<json> parse_values(const std::string& list, const std::string& where) {
  std::vector<json> values;
  std::size_t start = 0;
  for (;;) {
    const auto comma = list.find(',', start);
    const std::string v = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (v.empty()) throw InputError(where, "has an empty value (two commas, or a comma at an end)", kSweepFix);
    json parsed;
    try {
      parsed = json::parse(v);
    } catch (const std::exception&) {
      parsed = v;
    }
    for (const auto& w : values)
      if (w == parsed) throw InputError(where, "lists the value " + v + " twice", "give each value once");
    values.push_back(parsed);
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

// Which plugins the key reaches (sweep.hpp), and the column header.
void classify_key(Sweep& s, const std::string& where) {
  s.name = s.key.substr(s.key.rfind('.') + 1);  // the column header; the whole key when two would coincide
  const std::string by_plugin = "boundary.params_by_plugin.", params = "boundary.params.";
  if (s.key.rfind(by_plugin, 0) == 0) {
    const std::string rest = s.key.substr(by_plugin.size());
    const auto dot = rest.find('.');
    if (dot == std::string::npos || dot + 1 >= rest.size())
      throw InputError(where, "names no parameter: write boundary.params_by_plugin.PLUGIN.PARAMETER", kSweepFix);
    s.only_plugin = rest.substr(0, dot);
    s.param = rest.substr(dot + 1);
    s.name = s.param;
  } else if (s.key.rfind(params, 0) == 0) {
    s.param = s.key.substr(params.size());
    s.name = s.param;
  } else if (s.key == "boundary" || s.key.rfind("boundary.name", 0) == 0) {
    throw InputError(where, "sweeps the plugin itself", "use --boundaries a,b,... for the plugins");
  }
}

Sweep parse_sweep(const std::string& text) {
  const std::string where = "--sweep " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(where, "is not KEY=v1,v2,...", kSweepFix);
  Sweep s;
  s.text = text;
  s.key = text.substr(0, eq);
  if (s.key.find_first_of(" \t,") != std::string::npos || s.key.front() == '.' || s.key.back() == '.' ||
      s.key.find("..") != std::string::npos)
    throw InputError(where, "the key '" + s.key + "' is not a dotted scenario key", kSweepFix);
  s.values = parse_values(text.substr(eq + 1), where);
  classify_key(s, where);
  return s;
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == '=') ? c : '_';
  return out;
}

}  // namespace

std::vector<Sweep> parse_sweeps(const CompareOptions& o) {
  std::vector<Sweep> sweeps;
  for (const auto& text : o.sweeps) {
    sweeps.push_back(parse_sweep(text));
    for (std::size_t k = 0; k + 1 < sweeps.size(); ++k)
      if (sweeps[k].key == sweeps.back().key)
        throw InputError("--sweep " + text, "sweeps " + sweeps.back().key + " a second time", "list all its values in one --sweep");
    for (const auto& set : o.sets)
      if (set.rfind(sweeps.back().key + "=", 0) == 0)
        throw InputError("--sweep " + text, "sweeps a key that --set " + set + " fixes", "drop one of them");
  }
  // Short column names must tell the keys apart; when two coincide, both show the whole key.
  for (auto& s : sweeps)
    for (const auto& t : sweeps)
      if (&s != &t && s.name == t.name) s.name = s.key;
  return sweeps;
}

std::string value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string parameter_root(const std::string& p) { return p.substr(0, p.find('.')); }

bool declares_parameter(const PluginInfo& plugin, const std::string& param) {
  const std::string root = parameter_root(param);
  return std::any_of(plugin.parameters.begin(), plugin.parameters.end(), [&](const ParameterSpec& p) { return p.name == root; });
}

bool sweep_applies(const Sweep& s, const PluginInfo& plugin) {
  if (!s.only_plugin.empty()) return plugin.name == s.only_plugin;
  if (!s.param.empty()) return declares_parameter(plugin, s.param);
  return true;
}

std::vector<std::vector<SweepValue>> sweep_combinations(const std::vector<Sweep>& sweeps, const PluginInfo& plugin) {
  std::vector<std::vector<SweepValue>> combos = {{}};
  for (const auto& s : sweeps) {
    if (!sweep_applies(s, plugin)) continue;
    std::vector<std::vector<SweepValue>> next;
    for (const auto& c : combos)
      for (const auto& v : s.values) {
        auto d = c;
        d.push_back({s.key, s.name, v});
        next.push_back(d);
      }
    combos = next;
  }
  return combos;
}

std::string case_folder(const std::string& boundary, const std::vector<SweepValue>& combo) {
  std::string f = boundary;
  for (std::size_t k = 0; k < combo.size(); ++k) f += (k == 0 ? "__" : "_") + sanitize(combo[k].name + "=" + value_text(combo[k].value));
  return f;
}

}  // namespace wallbench::driver
