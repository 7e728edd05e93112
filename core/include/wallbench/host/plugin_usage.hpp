#pragma once
// A plugin's Usage table (parameter, meaning, unit, default) generated from its PluginInfo, the one
// source of the facts: `wallbench plugins --markdown` prints it, each plugin header's "Usage"
// block is this text, and a unit test keeps the two equal.
#include <string>

#include "wallbench/plugin_api.hpp"

namespace wallbench {

// Markdown, columns padded to equal width (counted in characters, not bytes), one line per
// parameter in PluginInfo order, each line ending in '\n'.
std::string usage_table(const PluginInfo& info);

}  // namespace wallbench
