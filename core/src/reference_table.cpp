#include "wallbench/reference_table.hpp"

#include <fstream>
#include <sstream>

#include "wallbench/errors.hpp"

namespace wallbench {
namespace fs = std::filesystem;

Reference read_reference(const fs::path& file, const std::string& where) {
  std::ifstream in(file);
  if (!in) throw InputError(where, "cannot open reference data " + file.string(), "check the path (relative to the scenario file)");
  Reference ref;
  ref.file = file.string();
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (ref.source.empty()) ref.source = line.substr(line.find_first_not_of("# "));
      continue;
    }
    if (!header_seen) {
      header_seen = true;
      continue;
    }  // column names
    std::stringstream ss(line);
    double a, b;
    char comma;
    if (ss >> a >> comma >> b) ref.points.emplace_back(a, b);
  }
  if (ref.points.empty())
    throw InputError(where, "reference data " + file.string() + " has no data rows", "give a CSV: comment lines, a header, x,y rows");
  return ref;
}

}  // namespace wallbench
