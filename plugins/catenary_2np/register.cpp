// The library entry points of `catenary_2np` (catenary_2np.hpp). Registration lives apart from the
// implementation so that tests and fixtures link the implementation (the object library
// wallbench_plugin_catenary_2np_objects) without a second set of exports.
#include "wallbench/plugin_export.hpp"

#include "catenary_2np.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::Catenary2nP)
