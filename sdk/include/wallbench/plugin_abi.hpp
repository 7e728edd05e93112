#pragma once
// The ABI tag of the plugin SDK: what a plugin library and the host that loads it must agree on
// beyond the API version — the compiler (family and major version: the layout of std::string,
// std::vector and the vtables they generate) and the sizes of every struct that crosses the
// boundary. The export macro (plugin_export.hpp) stamps it into each library; the host compares
// it with its own and refuses a mismatch, naming both (a plugin built against other headers would
// otherwise read fields at the wrong offsets without a word).
#include <cstdint>
#include <cstring>
#include <string>

#include "wallbench/plugin_api.hpp"

namespace wallbench {

struct PluginAbiTag {
  std::uint32_t api_version;
  char compiler[8];  // "gcc" or "clang"
  std::uint32_t compiler_major;
  std::uint32_t cxx11_string_abi;  // _GLIBCXX_USE_CXX11_ABI
  std::uint32_t sizes[7];          // SetupContext, StepContext, FluidParticles, WallParticles, WallTerms, PluginInfo, ParameterSet

  friend bool operator==(const PluginAbiTag& a, const PluginAbiTag& b) {
    return a.api_version == b.api_version && std::strncmp(a.compiler, b.compiler, sizeof a.compiler) == 0 &&
           a.compiler_major == b.compiler_major && a.cxx11_string_abi == b.cxx11_string_abi &&
           std::memcmp(a.sizes, b.sizes, sizeof a.sizes) == 0;
  }
};

inline constexpr PluginAbiTag kPluginAbiTag {
  WALLBENCH_PLUGIN_API_VERSION,
#if defined(__clang__)
      "clang", static_cast<std::uint32_t>(__clang_major__),
#elif defined(__GNUC__)
      "gcc", static_cast<std::uint32_t>(__GNUC__),
#else
      "other", 0u,
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
      static_cast<std::uint32_t>(_GLIBCXX_USE_CXX11_ABI),
#else
      0u,
#endif
  {
    static_cast<std::uint32_t>(sizeof(SetupContext)), static_cast<std::uint32_t>(sizeof(StepContext)),
        static_cast<std::uint32_t>(sizeof(FluidParticles)), static_cast<std::uint32_t>(sizeof(WallParticles)),
        static_cast<std::uint32_t>(sizeof(WallTerms)), static_cast<std::uint32_t>(sizeof(PluginInfo)),
        static_cast<std::uint32_t>(sizeof(ParameterSet))
  }
};

// "api 2, gcc 12, cxx11 abi 1, sizes SetupContext 24 StepContext 48 ..." for messages.
inline std::string describe(const PluginAbiTag& t) {
  static const char* names[7] = {"SetupContext", "StepContext", "FluidParticles", "WallParticles",
                                 "WallTerms",    "PluginInfo",  "ParameterSet"};
  std::string s = "api " + std::to_string(t.api_version) + ", " + std::string(t.compiler, strnlen(t.compiler, sizeof t.compiler)) + " " +
                  std::to_string(t.compiler_major) + ", cxx11 string abi " + std::to_string(t.cxx11_string_abi) + ", sizes";
  for (int k = 0; k < 7; ++k) s += std::string(" ") + names[k] + " " + std::to_string(t.sizes[k]);
  return s;
}

}  // namespace wallbench
