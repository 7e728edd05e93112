#pragma once
// A reference table of experiment or theory (experiments/data), read for the scenario's validation
// sections and for the pressure sensors' scores. Its own unit, below both: the scenario reader
// uses the sensors, and both read references.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wallbench {

struct Reference {  // a (x, y) table read from experiments/data
  std::string file, source;
  std::vector<std::pair<double, double>> points;
};

// Reads a 2-column CSV with '#' comment lines (the first comment line is the source).
Reference read_reference(const std::filesystem::path& file, const std::string& where);

}  // namespace wallbench
