#pragma once
// The plugin host: discovers wall-treatment libraries, checks their API version, and creates
// treatments whose deleter keeps the library loaded (LAMMPS plugin.cpp style, with Boost.DLL).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wallbench/plugin_api.hpp"

namespace wallbench {

// A discovered plugin. Holding a LoadedPlugin keeps its library loaded.
class LoadedPlugin {
 public:
  const PluginInfo& info() const { return info_; }
  const std::filesystem::path& path() const { return path_; }
  std::uint32_t api_version() const { return api_version_; }
  // Creates a treatment. The returned pointer owns a reference to the library: the library is
  // unloaded only after the last object it created is destroyed.
  std::shared_ptr<BoundaryTreatment> create(const ParameterSet& params) const;
  // The plugin's info as `plugins --json` prints it.
  nlohmann::json describe() const;

 private:
  friend class PluginHost;
  struct Library;  // Boost.DLL handles (kept out of this header)
  std::shared_ptr<Library> library_;
  PluginInfo info_;
  std::filesystem::path path_;
  std::uint32_t api_version_ = 0;
};

class PluginHost {
 public:
  // Loads one library. Throws InputError naming the path when it is not a wallbench plugin, has a
  // different API version, or fails to load.
  static std::shared_ptr<LoadedPlugin> load(const std::filesystem::path& library);

  // The bundled plugin folder (next to the executable: ../lib/wallbench/plugins).
  static std::filesystem::path bundled_folder();

  // Search order: bundled folder, each folder of WALLBENCH_PLUGIN_PATH, `extra_folders`
  // (--plugin-path), then explicit library files. Later entries with the same name replace
  // earlier ones (so a user's plugin can shadow a bundled one; the replacement is reported in
  // `shadowed()`). Broken libraries found by folder scanning are reported in `problems()`;
  // explicit files that fail are errors.
  void discover(const std::vector<std::filesystem::path>& extra_folders, const std::vector<std::filesystem::path>& explicit_files);

  const std::vector<std::shared_ptr<LoadedPlugin>>& plugins() const { return plugins_; }
  const std::vector<std::string>& problems() const { return problems_; }
  const std::vector<std::string>& shadowed() const { return shadowed_; }
  // Throws InputError listing the known names when `name` is not found.
  std::shared_ptr<LoadedPlugin> find(const std::string& name, const std::string& where) const;

 private:
  void add(std::shared_ptr<LoadedPlugin> plugin);
  void scan_folder(const std::filesystem::path& folder);
  std::vector<std::shared_ptr<LoadedPlugin>> plugins_;
  std::vector<std::string> problems_, shadowed_;
};

}  // namespace wallbench
