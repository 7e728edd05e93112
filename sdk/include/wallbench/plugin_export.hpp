#pragma once
// The entry points of a plugin library, exported through Boost.DLL aliases:
//     wallbench_api_version   const std::uint32_t   == WALLBENCH_PLUGIN_API_VERSION, read first
//     wallbench_abi_tag       const PluginAbiTag    compiler and struct sizes (plugin_abi.hpp)
//     wallbench_plugin_info   PluginInfo()          name, version, citation, parameters
//     wallbench_create        BoundaryTreatment*(const ParameterSet&)
// Include this in the one source that registers the plugin (plugins/<name>/register.cpp) and use
// WALLBENCH_REGISTER_PLUGIN there once; the implementation itself includes only plugin_api.hpp, so
// it can be linked into tests and fixtures without exporting a second plugin.
#include <cstdint>

#include <boost/dll/alias.hpp>

#include "wallbench/plugin_abi.hpp"
#include "wallbench/plugin_api.hpp"

// The class needs a static `PluginInfo info()` and a constructor taking `const wallbench::ParameterSet&`.
#define WALLBENCH_REGISTER_PLUGIN(PluginClass)                                                                        \
  namespace wallbench_plugin_entry {                                                                                  \
  const std::uint32_t api_version = WALLBENCH_PLUGIN_API_VERSION;                                                     \
  const ::wallbench::PluginAbiTag abi_tag = ::wallbench::kPluginAbiTag;                                               \
  ::wallbench::PluginInfo plugin_info() { return PluginClass::info(); }                                               \
  ::wallbench::BoundaryTreatment* create(const ::wallbench::ParameterSet& params) { return new PluginClass(params); } \
  }                                                                                                                   \
  BOOST_DLL_ALIAS(wallbench_plugin_entry::api_version, wallbench_api_version)                                         \
  BOOST_DLL_ALIAS(wallbench_plugin_entry::abi_tag, wallbench_abi_tag)                                                 \
  BOOST_DLL_ALIAS(wallbench_plugin_entry::plugin_info, wallbench_plugin_info)                                         \
  BOOST_DLL_ALIAS(wallbench_plugin_entry::create, wallbench_create)
