#pragma once
// The host's up-front check of a plugin's declared ContainerSupport against the scenario's
// container: a pair the treatment cannot hold is refused before anything runs, naming the corner
// that excludes it and the plugins whose declarations accept it (docs/writing-a-plugin.md "Containers").
#include <memory>
#include <string>
#include <vector>

#include "wallbench/geometry/container.hpp"
#include "wallbench/host/plugin_host.hpp"

namespace wallbench {

// The first corner of `container` that `support` excludes, described ("re-entrant corner at
// (0.1, 0.2), 270° between the walls; ..."), or "" when the container is supported.
std::string unsupported_feature(const ContainerSupport& support, const geometry::Container& container);

// Throws UnsupportedContainer (where = `where`, the scenario's /container path) when `plugin`
// declares that it does not support `container`; `candidates` are searched for alternatives.
void check_container_support(const LoadedPlugin& plugin, const geometry::Container& container, const std::string& where,
                             const std::vector<std::shared_ptr<LoadedPlugin>>& candidates);

// Refuses a plugin that does not declare moving walls (PluginInfo::moving_walls) for a scenario
// that moves one, naming the plugins that do.
void check_moving_wall_support(const LoadedPlugin& plugin, const std::string& where,
                               const std::vector<std::shared_ptr<LoadedPlugin>>& candidates);
// A scenario with wall bodies besides the container under a plugin that does not declare
// MovingWallSupport::bodies: refused the same way, naming the plugins that do.
void check_wall_body_support(const LoadedPlugin& plugin, const std::string& where,
                             const std::vector<std::shared_ptr<LoadedPlugin>>& candidates);

}  // namespace wallbench
