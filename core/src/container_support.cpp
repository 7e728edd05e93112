// Up-front refusal of a container a plugin declares it cannot hold (wallbench/host/container_support.hpp).
#include "wallbench/host/container_support.hpp"

#include <cstdio>

#include "wallbench/errors.hpp"

namespace wallbench {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string describe(const geometry::Corner& c) {
  return std::string(c.reentrant() ? "re-entrant corner" : "corner") + " at (" + fixed(c.point.x, 4) + ", " + fixed(c.point.y, 4) +
         ") m with " + fixed(c.interior_angle_deg, 1) + "° between the walls";
}

}  // namespace

std::string unsupported_feature(const ContainerSupport& support, const geometry::Container& container) {
  for (const auto& c : container.corners()) {
    if (c.reentrant() && !support.reentrant_corners) return describe(c) + ", and it supports no re-entrant corner";
    if (!c.reentrant() && c.interior_angle_deg < support.min_corner_angle_deg)
      return describe(c) + ", and it supports corners of " + fixed(support.min_corner_angle_deg, 1) + "° or wider";
  }
  return "";
}

void check_container_support(const LoadedPlugin& plugin, const geometry::Container& container, const std::string& where,
                             const std::vector<std::shared_ptr<LoadedPlugin>>& candidates) {
  const ContainerSupport& support = plugin.info().containers;
  const std::string feature = unsupported_feature(support, container);
  if (feature.empty()) return;
  std::string alternatives;
  for (const auto& other : candidates)
    if (other->info().name != plugin.info().name && unsupported_feature(other->info().containers, container).empty())
      alternatives += (alternatives.empty() ? "" : ", ") + other->info().name;
  throw UnsupportedContainer(
      where,
      "plugin '" + plugin.info().name + "' does not support this container: " + feature +
          (support.limitation.empty() ? "" : " (" + support.limitation + ")"),
      (alternatives.empty() ? std::string("change the container") : "use a plugin that declares support for it (" + alternatives + ")") +
          ", or change the container (`wallbench plugins` lists what each plugin supports)");
}

namespace {
// The plugins among `candidates` that declare a feature, as a list for a message.
template <class Declares>
std::string plugins_that(const std::vector<std::shared_ptr<LoadedPlugin>>& candidates, Declares&& declares) {
  std::string names;
  for (const auto& other : candidates)
    if (declares(other->info().moving_walls)) names += (names.empty() ? "" : ", ") + other->info().name;
  return names;
}
}  // namespace

void check_moving_wall_support(const LoadedPlugin& plugin, const std::string& where,
                               const std::vector<std::shared_ptr<LoadedPlugin>>& candidates) {
  const MovingWallSupport& support = plugin.info().moving_walls;
  if (support.supported) return;
  const std::string alternatives = plugins_that(candidates, [](const MovingWallSupport& s) { return s.supported; });
  throw UnsupportedContainer(
      where,
      "plugin '" + plugin.info().name + "' does not support moving walls" +
          (support.limitation.empty() ? " (it declares no moving-wall form)" : " (" + support.limitation + ")"),
      (alternatives.empty() ? std::string("remove the motion") : "use a plugin that moves walls (" + alternatives + ")") +
          ", or remove the motion (docs/writing-a-plugin.md \"Moving walls\")");
}

void check_wall_body_support(const LoadedPlugin& plugin, const std::string& where,
                             const std::vector<std::shared_ptr<LoadedPlugin>>& candidates) {
  const MovingWallSupport& support = plugin.info().moving_walls;
  if (support.bodies) return;
  const std::string alternatives = plugins_that(candidates, [](const MovingWallSupport& s) { return s.bodies; });
  throw UnsupportedContainer(
      where,
      "plugin '" + plugin.info().name + "' does not support wall bodies besides the container" +
          (support.bodies_limitation.empty() ? " (it declares none)" : " (" + support.bodies_limitation + ")"),
      (alternatives.empty() ? std::string("remove the bodies") : "use a plugin that supports them (" + alternatives + ")") +
          ", or remove \"bodies\" (docs/writing-a-plugin.md \"Wall bodies\")");
}

}  // namespace wallbench
