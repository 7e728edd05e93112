#include "wallbench/atomic_file.hpp"

#include <fstream>

#include "wallbench/errors.hpp"

namespace wallbench {

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw InputError(path.string(), "cannot write output file", "check that the output folder is writable");
    out << text;
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace wallbench
