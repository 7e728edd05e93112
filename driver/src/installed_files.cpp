#include "wallbench/driver/installed_files.hpp"

#include "wallbench/driver/scheduler.hpp"

#ifndef WALLBENCH_SOURCE_DIR
#define WALLBENCH_SOURCE_DIR ""
#endif

namespace wallbench::driver {

namespace fs = std::filesystem;

fs::path find_installed_file(const fs::path& relative, const fs::path& source_relative) {
  const fs::path installed = fs::path(self_executable()).parent_path() / ".." / "share" / "wallbench" / relative;
  std::error_code ec;
  if (fs::exists(installed, ec)) return installed.lexically_normal();
  if (std::string(WALLBENCH_SOURCE_DIR).size()) {
    const fs::path source = fs::path(WALLBENCH_SOURCE_DIR) / (source_relative.empty() ? relative : source_relative);
    if (fs::exists(source, ec)) return source;
  }
  return {};
}

}  // namespace wallbench::driver
