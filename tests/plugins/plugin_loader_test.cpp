// The plugin loader against real shared libraries (tests/plugins/CMakeLists.txt): the test
// plugin's planner and scenario join the registries with the loader's provenance and run a
// trial; a ConfigError thrown inside the plugin is caught here as a ConfigError (one copy of
// the framework); every way a library can be refused is a one-line ConfigError naming it, and
// leaves the registries as they were.
#include "rtplan/framework/plugin_loader.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/builtin.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/plugin.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/framework/trial.hpp"

#if !defined(RTPLAN_TEST_PLUGIN) || !defined(RTPLAN_WRONG_ABI_PLUGIN) || \
    !defined(RTPLAN_CLASHING_PLUGIN) || !defined(RTPLAN_FRAMEWORK_LIBRARY)
#error "tests/plugins/CMakeLists.txt defines the paths of the test libraries"
#endif

namespace rtplan {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

/// A fresh folder per test, removed afterwards.
class PluginLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("rtplan_plugins_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A copy of a library under another name: dlopen loads it as another library.
  std::string copyOf(const std::string& library, const std::string& name) const {
    const fs::path target = dir_ / name;
    fs::copy_file(library, target, fs::copy_options::overwrite_existing);
    return target.string();
  }

  /// Expects `load(path)` to be refused with one line "plugin '<path>': ...<problem>...", and
  /// the registries to be unchanged.
  void expectRefused(const std::string& path, const std::string& problem) {
    const std::vector<std::string> planners = registries_.planners.names();
    const std::vector<std::string> scenarios = registries_.environments.names();
    try {
      loader_.load(path);
      ADD_FAILURE() << path << " was loaded";
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      EXPECT_THAT(message, StartsWith("plugin '" + path + "': "));
      EXPECT_THAT(message, HasSubstr(problem));
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    EXPECT_EQ(registries_.planners.names(), planners);
    EXPECT_EQ(registries_.environments.names(), scenarios);
  }

  fs::path dir_;
  Registries registries_ = makeBuiltinRegistries();
  PluginLoader loader_{registries_};
};

TEST_F(PluginLoaderTest, AddsThePluginsEntriesWithTheLoadersProvenance) {
  const LoadedPlugin plugin = loader_.load(RTPLAN_TEST_PLUGIN);
  const std::string library = fs::canonical(RTPLAN_TEST_PLUGIN).string();
  EXPECT_EQ(plugin.name, "test_plugin");
  EXPECT_EQ(plugin.version, "1.2.3");
  EXPECT_EQ(plugin.rtplanVersion, RTPLAN_VERSION_STRING);
  EXPECT_EQ(plugin.library, library);
  EXPECT_THAT(plugin.planners, ElementsAre("growing_line", "straight_line"));
  EXPECT_THAT(plugin.scenarios, ElementsAre("open_field"));

  // The plugin claims "builtin" for its planner; the loader does not believe it.
  const Provenance& planner = registries_.planners.get("straight_line").provenance;
  EXPECT_EQ(planner.origin, "test_plugin");
  EXPECT_EQ(planner.version, "1.2.3");
  EXPECT_EQ(planner.library, library);
  EXPECT_EQ(registries_.environments.get("open_field").provenance.origin, "test_plugin");

  const Provenance& builtin = registries_.planners.get("fmt_star").provenance;
  EXPECT_EQ(builtin.origin, "builtin");
  EXPECT_EQ(builtin.version, RTPLAN_VERSION_STRING);
  EXPECT_EQ(builtin.library, "");
  ASSERT_EQ(loader_.plugins().size(), 1U);
}

TEST_F(PluginLoaderTest, ThePluginsPlannerRunsATrialAndTheRecordNamesItsOrigin) {
  loader_.load(RTPLAN_TEST_PLUGIN);
  const Scenario field = registries_.environments.get("open_field")
                             .factory(ParamSet::resolve(
                                 registries_.environments.get("open_field").schema, {}, "test"));
  TrialConfig config;
  config.experiment = Experiment::kMoveAtOnce;
  const TrialResult result = runTrial(field, registries_.planners.get("straight_line"), config);
  EXPECT_EQ(result.record.status, TrialStatus::kReachedGoal);
  EXPECT_DOUBLE_EQ(*result.record.plannedCost, 18.0);  // (1, 5) to (19, 5)
  EXPECT_EQ(result.record.plannerOrigin, "test_plugin");
  EXPECT_EQ(result.record.plannerVersion, "1.2.3");
  const nlohmann::json json = toJson(result.record);
  EXPECT_EQ(json.at("planner_origin"), "test_plugin");
  EXPECT_EQ(json.at("planner_version"), "1.2.3");

  const TrialResult builtin = runTrial(field, registries_.planners.get("fmt_star"), config);
  EXPECT_EQ(toJson(builtin.record).at("planner_origin"), "builtin");
  EXPECT_EQ(toJson(builtin.record).at("planner_version"), RTPLAN_VERSION_STRING);
}

TEST_F(PluginLoaderTest, AConfigErrorThrownInThePluginIsCaughtAsConfigError) {
  loader_.load(RTPLAN_TEST_PLUGIN);
  const EnvironmentEntry& field = registries_.environments.get("open_field");
  TrialConfig config;
  config.plannerParams["max_length"] = "1";  // shorter than the 18 m of the field
  try {
    runTrial(field.factory(ParamSet::resolve(field.schema, {}, "test")),
             registries_.planners.get("straight_line"), config);
    ADD_FAILURE() << "the plugin's factory accepted max_length=1";
  } catch (const ConfigError& e) {  // a second copy of the framework would miss this handler
    EXPECT_THAT(e.what(), HasSubstr("max_length (1) is shorter than the start-goal distance"));
  }
  EXPECT_THROW(field.factory(ParamSet::resolve(field.schema, {{"width", "3"}}, "test")),
               ConfigError);
}

TEST_F(PluginLoaderTest, LoadsTheSameFileOnceUnderAnySpelling) {
  loader_.load(RTPLAN_TEST_PLUGIN);
  const fs::path file(RTPLAN_TEST_PLUGIN);
  const LoadedPlugin again = loader_.load((file.parent_path() / "." / file.filename()).string());
  EXPECT_EQ(again.name, "test_plugin");
  EXPECT_EQ(loader_.plugins().size(), 1U);
}

TEST_F(PluginLoaderTest, RefusesAMissingFile) {
  expectRefused((dir_ / "libnowhere.so").string(), "no such file");
}

TEST_F(PluginLoaderTest, RefusesADirectory) { expectRefused(dir_.string(), "is a directory"); }

TEST_F(PluginLoaderTest, RefusesAFileThatIsNotASharedLibrary) {
  const std::string path = (dir_ / "libtext.so").string();
  std::ofstream(path) << "not an ELF file\n";
  expectRefused(path, "cannot load the library: ");
}

TEST_F(PluginLoaderTest, RefusesASharedLibraryWithoutTheEntryPoint) {
  expectRefused(RTPLAN_FRAMEWORK_LIBRARY,
                "not an rtplan plugin: it does not define the symbol 'rtplan_plugin_info'");
}

TEST_F(PluginLoaderTest, RefusesAnotherAbiBeforeCallingAnything) {
  // Its registration function aborts: reaching the next line means it was not called.
  expectRefused(RTPLAN_WRONG_ABI_PLUGIN,
                fmt::format("plugin ABI version 1, but rtplan {} loads ABI version {} only",
                            RTPLAN_VERSION_STRING, kPluginAbiVersion));
  EXPECT_TRUE(loader_.plugins().empty());
}

TEST_F(PluginLoaderTest, RefusesAPlannerNameThatIsTakenAndRegistersNothingOfIt) {
  expectRefused(RTPLAN_CLASHING_PLUGIN,
                "clashing_plugin 0.1.0: planner 'fmt_star' is already registered by builtin");
  EXPECT_FALSE(registries_.environments.contains("clash_scenario"));
  EXPECT_EQ(registries_.planners.get("fmt_star").provenance.origin, "builtin");
}

TEST_F(PluginLoaderTest, RefusesASecondPluginOfTheSameName) {
  loader_.load(RTPLAN_TEST_PLUGIN);
  expectRefused(copyOf(RTPLAN_TEST_PLUGIN, "libcopy.so"),
                "a plugin named 'test_plugin' is already loaded, from '" +
                    fs::canonical(RTPLAN_TEST_PLUGIN).string() + "'");
}

TEST_F(PluginLoaderTest, SearchPathLoadsFilesAndDirectoriesInSortedOrder) {
  const fs::path folder = dir_ / "plugins";
  fs::create_directories(folder);
  copyOf(RTPLAN_TEST_PLUGIN, "plugins/a_test.so");
  std::ofstream(folder / "README") << "not a library, and not *.so: ignored\n";
  loader_.loadSearchPath("::" + folder.string() + ":");
  ASSERT_EQ(loader_.plugins().size(), 1U);
  EXPECT_EQ(loader_.plugins()[0].name, "test_plugin");

  // b_clash.so sorts after a_test.so: the test plugin is loaded, then the clash refused.
  copyOf(RTPLAN_CLASHING_PLUGIN, "plugins/b_clash.so");
  Registries fresh = makeBuiltinRegistries();
  PluginLoader loader(fresh);
  EXPECT_THROW(loader.loadSearchPath(folder.string()), ConfigError);
  ASSERT_EQ(loader.plugins().size(), 1U);
  EXPECT_TRUE(fresh.planners.contains("straight_line"));

  // ... and the other way round, 0_clash.so first: nothing is loaded.
  fs::rename(folder / "b_clash.so", folder / "0_clash.so");
  Registries other = makeBuiltinRegistries();
  PluginLoader first(other);
  EXPECT_THROW(first.loadSearchPath(folder.string()), ConfigError);
  EXPECT_TRUE(first.plugins().empty());
  EXPECT_FALSE(other.planners.contains("straight_line"));
}

TEST_F(PluginLoaderTest, SearchPathRefusesAMissingEntry) {
  EXPECT_THROW(loader_.loadSearchPath(RTPLAN_TEST_PLUGIN + std::string(":/nonexistent/x.so")),
               ConfigError);
  // The entries before the missing one stay loaded; the CLI exits anyway.
  EXPECT_EQ(loader_.plugins().size(), 1U);
}

}  // namespace
}  // namespace rtplan
