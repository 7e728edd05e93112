#pragma once
// Where the files the commands read at run time are: the copy installed beside the running
// executable (<prefix>/share/wallbench/<relative>) first, so an installed wallbench never reads
// the source tree it was built from (which may have changed or gone); else the source tree's
// (a build tree's binary).
#include <filesystem>

namespace wallbench::driver {

// The file or folder `relative` under share/wallbench (e.g. "plots/plot_comparison.py",
// "conformance/bounds.json", "templates/plugin"), or an empty path when neither copy exists.
//   installed:   <exe dir>/../share/wallbench/<relative>
//   source tree: <source>/<source_relative>  (empty source_relative: <source>/<relative>)
std::filesystem::path find_installed_file(const std::filesystem::path& relative, const std::filesystem::path& source_relative = {});

}  // namespace wallbench::driver
