// The plugin host: loads `dynamic`, refuses wrong API versions and non-plugins with clear messages,
// validates parameters, keeps the library loaded while objects live.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "wallbench/host/plugin_host.hpp"
#include "wallbench/plugin_abi.hpp"

using namespace wallbench;
namespace fs = std::filesystem;

namespace {
fs::path plugin_file(const std::string& name) { return fs::path(WALLBENCH_PLUGIN_DIR) / ("libwallbench_" + name + ".so"); }
std::string message_of(const fs::path& lib) {
  try {
    PluginHost::load(lib);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PluginHost, LoadsDynamicAndReportsItsInfo) {
  auto plugin = PluginHost::load(plugin_file("dynamic"));
  EXPECT_EQ(plugin->info().name, "dynamic");
  EXPECT_EQ(plugin->api_version(), WALLBENCH_PLUGIN_API_VERSION);
  EXPECT_NE(plugin->info().reference.find("Crespo"), std::string::npos);
  EXPECT_FALSE(plugin->info().parameters.empty());
  const auto j = plugin->describe();
  for (const char* key : {"name", "version", "api_version", "summary", "reference", "path", "parameters"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(PluginHost, RefusesAWrongApiVersionBeforeCallingTheFactory) {
  // The fixture aborts if its info() or factory is ever called.
  const std::string msg = message_of(fs::path(WALLBENCH_FIXTURE_DIR) / "libwallbench_fixture_wrong_api.so");
  // The fixture is built one version ahead of this wallbench: the message names both.
  EXPECT_NE(msg.find("API version " + std::to_string(WALLBENCH_PLUGIN_API_VERSION + 1)), std::string::npos) << msg;
  EXPECT_NE(msg.find("speaks version " + std::to_string(WALLBENCH_PLUGIN_API_VERSION)), std::string::npos) << msg;
  EXPECT_NE(msg.find("rebuild"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libwallbench_fixture_wrong_api.so"), std::string::npos) << msg;
}

TEST(PluginHost, RefusesAPluginOfThePreviousApiVersionNamingBoth) {
  // API 3 added the fluid grid to the refresh stage and split the wall velocities: a plugin built
  // for API 2 is refused before any call into it, with both versions and where to read what changed.
  const std::string msg = message_of(fs::path(WALLBENCH_FIXTURE_DIR) / "libwallbench_fixture_old_api.so");
  EXPECT_NE(msg.find("API version " + std::to_string(WALLBENCH_PLUGIN_API_VERSION - 1)), std::string::npos) << msg;
  EXPECT_NE(msg.find("speaks version " + std::to_string(WALLBENCH_PLUGIN_API_VERSION)), std::string::npos) << msg;
  EXPECT_NE(msg.find("Plugin API versions"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libwallbench_fixture_old_api.so"), std::string::npos) << msg;
}

TEST(PluginHost, RefusesALibraryBuiltWithAnotherAbiNamingBothTags) {
  const std::string msg = message_of(fs::path(WALLBENCH_FIXTURE_DIR) / "libwallbench_fixture_wrong_abi.so");
  wallbench::PluginAbiTag theirs = wallbench::kPluginAbiTag;
  theirs.sizes[1] += 8;
  EXPECT_NE(msg.find("another ABI (" + wallbench::describe(theirs) + ")"), std::string::npos) << msg;
  EXPECT_NE(msg.find("this wallbench has " + wallbench::describe(wallbench::kPluginAbiTag)), std::string::npos) << msg;
  EXPECT_NE(msg.find("StepContext " + std::to_string(sizeof(wallbench::StepContext) + 8)), std::string::npos) << msg;
}

TEST(PluginHost, RefusesALibraryThatIsNotAPlugin) {
  const std::string msg = message_of(fs::path(WALLBENCH_FIXTURE_DIR) / "libwallbench_fixture_no_alias.so");
  EXPECT_NE(msg.find("is not a wallbench plugin"), std::string::npos) << msg;
}

TEST(PluginHost, RefusesAFileThatIsNotALibrary) {
  const auto dir = test::temp_dir("not_a_library");
  const auto fake = test::write_text(dir / "libwallbench_fake.so", "this is text, not ELF");
  const std::string msg = message_of(fake);
  EXPECT_NE(msg.find("is not a wallbench plugin"), std::string::npos) << msg;
  EXPECT_NE(msg.find(fake.string()), std::string::npos) << msg;
}

TEST(PluginHost, DiscoveryReportsBrokenLibrariesInAFolderAndKeepsTheGoodOnes) {
  const auto dir = test::temp_dir("discover");
  fs::copy_file(plugin_file("dynamic"), dir / "libwallbench_dynamic_copy.so");
  test::write_text(dir / "libwallbench_broken.so", "garbage");
  PluginHost host;
  host.discover({dir}, {});
  EXPECT_NO_THROW(host.find("dynamic", "test"));
  ASSERT_FALSE(host.problems().empty());
  EXPECT_NE(host.problems().front().find("libwallbench_broken.so"), std::string::npos);
}

TEST(PluginHost, UnknownPluginNameListsTheKnownOnes) {
  PluginHost host;
  host.discover({}, {});
  try {
    host.find("no_such_wall", "--boundary");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_wall"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("dynamic"), std::string::npos);
  }
}

TEST(PluginHost, UnknownParameterNamesTheKnownOnes) {
  auto plugin = PluginHost::load(plugin_file("dynamic"));
  try {
    ParameterSet::resolve(plugin->info().parameters, {{"layer", 3}}, "s.json: /boundary/params");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("s.json: /boundary/params/layer"), std::string::npos) << msg;
    EXPECT_NE(msg.find("layers"), std::string::npos) << msg;
  }
  EXPECT_THROW(ParameterSet::resolve(plugin->info().parameters, {{"layers", "two"}}, "p"), InputError);
}

TEST(PluginHost, ObjectsKeepTheLibraryLoaded) {
  std::shared_ptr<BoundaryTreatment> treatment;
  {
    auto plugin = PluginHost::load(plugin_file("dynamic"));
    treatment = plugin->create(ParameterSet::defaults(plugin->info().parameters));
  }  // the LoadedPlugin is gone; the object's deleter still holds the library
  EXPECT_EQ(treatment->stages() & kStageWallParticles, kStageWallParticles);  // a virtual call into the library
  treatment.reset();                                                          // destroyed first, then the library reference drops
}
