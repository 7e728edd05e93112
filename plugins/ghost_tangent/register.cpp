// The library entry points of `ghost_tangent` (ghost_tangent.hpp). Registration lives apart from the
// implementation so that tests and fixtures link the implementation (the object library
// wallbench_plugin_ghost_tangent_objects) without a second set of exports.
#include "wallbench/plugin_export.hpp"

#include "ghost_tangent.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::GhostTangent)
