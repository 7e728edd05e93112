// The library entry points of `adami_2012` (adami_2012.hpp); registration apart from the
// implementation, as for every bundled plugin (plugins/dynamic/register.cpp).
#include "wallbench/plugin_export.hpp"

#include "adami_2012.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::Adami2012)
