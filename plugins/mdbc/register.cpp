// The library entry points of `mdbc` (mdbc.hpp); registration apart from the
// implementation, as for every bundled plugin (plugins/dynamic/register.cpp).
#include "wallbench/plugin_export.hpp"

#include "mdbc.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::ModifiedDynamicBoundary)
