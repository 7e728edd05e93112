// The library entry points of `monaghan_2005` (monaghan_2005.hpp). Registration lives apart from the
// implementation so that tests and fixtures link the implementation (the object library
// wallbench_plugin_monaghan_2005_objects) without a second set of exports.
#include "wallbench/plugin_export.hpp"

#include "monaghan_2005.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::Monaghan2005)
