// The library entry points of `monaghan_kos` (monaghan_kos.hpp). Registration lives apart from the
// implementation so that tests and fixtures link the implementation (the object library
// wallbench_plugin_monaghan_kos_objects) without a second set of exports.
#include "wallbench/plugin_export.hpp"

#include "monaghan_kos.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::MonaghanKos)
