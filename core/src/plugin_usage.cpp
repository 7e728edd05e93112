#include "wallbench/host/plugin_usage.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace wallbench {

namespace {
std::size_t characters(const std::string& s) {  // UTF-8: count every byte that does not continue a character
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}
}  // namespace

std::string usage_table(const PluginInfo& info) {
  std::vector<std::array<std::string, 4>> rows = {{"parameter", "meaning", "unit", "default"}};
  for (const auto& p : info.parameters)
    rows.push_back(
        {p.name, p.description, p.unit, p.default_value.is_string() ? p.default_value.get<std::string>() : p.default_value.dump()});
  std::array<std::size_t, 4> width{};
  for (const auto& r : rows)
    for (int k = 0; k < 4; ++k) width[k] = std::max(width[k], characters(r[k]));
  auto line = [&](const std::array<std::string, 4>& r) {
    std::string s = "|";
    for (int k = 0; k < 4; ++k) s += " " + r[k] + std::string(width[k] - characters(r[k]), ' ') + " |";
    return s + "\n";
  };
  std::string out = line(rows[0]) + "|";
  for (int k = 0; k < 4; ++k) out += std::string(width[k] + 2, '-') + "|";
  out += "\n";
  for (std::size_t i = 1; i < rows.size(); ++i) out += line(rows[i]);
  return out;
}

}  // namespace wallbench
