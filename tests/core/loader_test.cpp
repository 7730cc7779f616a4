// The loader against good and deliberately broken plugin files (tests/core/broken_plugins).
#include <mint/core/loader.hpp>

#include <mint/sdk/sensor.hpp>

#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

#include <utility>

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace fs = std::filesystem;
using mint::core::LoadError;
using mint::core::PluginLoader;
using mint::core::PluginRecord;
using mint::sdk::PluginKind;

namespace {

const fs::path kDir = MINT_TEST_PLUGIN_DIR;

std::string file(const std::string& stem) { return (kDir / (stem + ".so")).string(); }

// The LoadError message of `f`, or "no error".
template <class F>
std::string load_error(F&& f) {
  try {
    f();
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

bool is_loaded(const std::string& path) {
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (!h) return false;
  dlclose(h);
  return true;
}

// A scratch directory removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("mint_loader_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

struct ContextHolder {
  mint::testing::PluginHost host;
  mint::sdk::Params params;
  mint::sdk::CreateContext ctx;
  explicit ContextHolder(const std::string& yaml) : ContextHolder(mint::sdk::Params::parse(yaml, "<test>")) {}
  explicit ContextHolder(mint::sdk::Params p)
      : params(std::move(p)), ctx{"S1",       params, *host.logger, host.events, host.services, host.channels, host,
                                  host.cycle, 7} {}
};

}  // namespace

TEST(PluginLoader, FindsAGoodPluginAndReadsItsRecord) {
  PluginLoader loader({kDir});
  const auto& info = loader.find(PluginKind::sensor, "good");
  EXPECT_STREQ(info.name, "good");
  EXPECT_STREQ(info.version, "1.2.3");
  EXPECT_STREQ(info.summary, "reports a fixed distance (loader tests)");
  EXPECT_EQ(info.kind, PluginKind::sensor);
  EXPECT_EQ(info.param_count, 1u);
  EXPECT_STREQ(info.params[0].key, "distance_mm");
  EXPECT_EQ(loader.file_of(info), kDir / "mint_sensor_good.so");
  // Opened once: a second lookup returns the same record.
  EXPECT_EQ(&loader.find(PluginKind::sensor, "good"), &info);
  EXPECT_EQ(&loader.open_file(kDir / "mint_sensor_good.so"), &info);
}

// How a "not found" says to extend the search path.
const std::string kExtendText =
    "Another directory joins the search path with MINT_PLUGIN_PATH=DIR (':'-separated), "
    "`plugin_path: [DIR]` in the configuration or --plugin-path DIR";
const std::string kExtend = ". " + kExtendText;      // after a sentence
const std::string kExtendAsked = " " + kExtendText;  // after "did you mean ...?"

TEST(PluginLoader, NotFoundListsEveryDirectoryAndSuggestsNamesOfThatKind) {
  const fs::path missing = kDir / "no_such_subdirectory";
  PluginLoader loader({missing, kDir});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "god"); }),
            "sensor plugin 'god' not found: no mint_sensor_god.so in " + missing.string() + " (no such directory), " +
                kDir.string() + "; did you mean 'good', 'throwing' or 'throws_plainly'?" + kExtendAsked);
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::robot, "sim_kuka"); }),
            "robot plugin 'sim_kuka' not found: no mint_robot_sim_kuka.so in " + missing.string() +
                " (no such directory), " + kDir.string() + "; no robot plugins were found there" + kExtend);
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::filter, "pas"); }),
            "filter plugin 'pas' not found: no mint_filter_pas.so in " + missing.string() + " (no such directory), " +
                kDir.string() + "; did you mean 'pass'?" + kExtendAsked);
}

TEST(PluginLoader, EmptySearchPathIsSaid) {
  PluginLoader loader({});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "good"); }),
            "sensor plugin 'good' not found: no mint_sensor_good.so in any directory (the plugin "
            "search path is empty); no sensor plugins were found there" +
                kExtend);
}

TEST(PluginLoader, RefusesAnotherAbiVersionNamingBoth) {
  PluginLoader loader({kDir});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "wrong_abi"); }),
            file("mint_sensor_wrong_abi") + ": built for mint ABI 999, this mint has ABI " +
                std::to_string(mint::sdk::kAbiVersion) + " (rebuild the plugin against this mint's SDK)");
}

TEST(PluginLoader, RefusesAnInfoRecordOfAnotherSize) {
  PluginLoader loader({kDir});
  const std::size_t expected = sizeof(mint::sdk::PluginInfo);
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "wrong_size"); }),
            file("mint_sensor_wrong_size") + ": its plugin info record has " + std::to_string(expected - 8) +
                " bytes, this mint expects " + std::to_string(expected) +
                " (built against a different SDK; rebuild the plugin)");
}

TEST(PluginLoader, RefusesAnotherBuildIdShowingBoth) {
  PluginLoader loader({kDir});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "other_build"); }),
            file("mint_sensor_other_build") +
                ": built with 'gcc-0;cxx11abi-0;eigen-0.0;eigen-align-0;spdlog-0.0', this mint with '" +
                mint::sdk::host_build_id() +
                "' (compiler, C++ library ABI, Eigen and spdlog must match; rebuild the plugin with "
                "the same toolchain)");
}

TEST(PluginLoader, RefusesTheWrongKind) {
  PluginLoader loader({kDir});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "wrong_kind"); }),
            file("mint_sensor_wrong_kind") + ": is a filter plugin, expected a sensor");
  // Open as a file, it is a fine filter: kind is a find() question.
  EXPECT_EQ(loader.open_file(file("mint_sensor_wrong_kind")).kind, PluginKind::filter);
}

TEST(PluginLoader, RefusesAFileThatHoldsAnotherName) {
  PluginLoader loader({kDir});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "misnamed"); }),
            file("mint_sensor_misnamed") +
                ": holds the plugin 'something_else', expected 'misnamed' (a plugin file must be "
                "named mint_sensor_something_else.so)");
}

TEST(PluginLoader, RefusesALibraryWithoutTheInfoSymbol) {
  PluginLoader loader({kDir});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "no_symbol"); }),
            file("mint_sensor_no_symbol") + ": not a mint plugin (no mint_plugin_info symbol)");
}

TEST(PluginLoader, PassesOnTheDynamicLoadersWords) {
  PluginLoader loader({kDir});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "not_elf"); }),
            file("mint_sensor_not_elf") + ": cannot be loaded: invalid ELF header");
  // RTLD_NOW: an unresolved symbol fails at load, not in the middle of a cycle.
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "unresolved"); }),
            file("mint_sensor_unresolved") +
                ": cannot be loaded: undefined symbol: mint_test_missing_function: the plugin needs a library that "
                "is not loaded, or one of another version: link it into the plugin (target_link_libraries) or "
                "rebuild the plugin against this mint");
}

TEST(PluginLoader, AnUndefinedStringOfTheOtherCxxAbiIsExplained) {
  // Built with _GLIBCXX_USE_CXX11_ABI=0: it calls sdk::Params::parse with the old std::string,
  // which libmint_sdk does not define. The build-id check never runs: the library does not load.
  PluginLoader loader({kDir});
  const std::string e = load_error([&] { loader.find(PluginKind::sensor, "old_string_abi"); });
  EXPECT_NE(e.find("cannot be loaded: undefined symbol: _Z"), std::string::npos) << e;
  EXPECT_NE(e.find(" (mint::sdk::"), std::string::npos) << e;  // demangled
  EXPECT_NE(e.find("the plugin was built with _GLIBCXX_USE_CXX11_ABI=0 and this mint with _GLIBCXX_USE_CXX11_ABI=1"),
            std::string::npos)
      << e;
}

TEST(PluginLoader, OpenFileOfAMissingFileOrADirectory) {
  PluginLoader loader({});
  EXPECT_EQ(load_error([&] { loader.open_file(kDir / "mint_sensor_absent.so"); }),
            file("mint_sensor_absent") + ": no such file");
  EXPECT_EQ(load_error([&] { loader.open_file(kDir); }), kDir.string() + ": not a regular file");
}

TEST(PluginLoader, RejectsNamesThatAreNotNames) {
  PluginLoader loader({kDir});
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, "../good"); }), "invalid sensor plugin name '../good'");
  EXPECT_EQ(load_error([&] { loader.find(PluginKind::sensor, ""); }), "invalid sensor plugin name ''");
}

TEST(PluginLoader, CreatesAnObjectWithValidatedParameters) {
  PluginLoader loader({kDir});
  const auto& info = loader.find(PluginKind::sensor, "good");
  ContextHolder c("{distance_mm: 250.5}");
  auto sensor = mint::sdk::owned_cast<mint::sdk::DistanceSensor>(loader.create(info, c.ctx));
  ASSERT_TRUE(sensor);
  mint::sdk::DistanceSample s;
  EXPECT_EQ(sensor->sample(1000, s), mint::sdk::Result::ok);
  EXPECT_EQ(s.distance_mm, 250.5);
  EXPECT_EQ(s.stamp_ns, 1000);
  EXPECT_TRUE(s.valid());
}

TEST(PluginLoader, SchemaViolationsAreLocatedConfigErrors) {
  PluginLoader loader({kDir});
  const auto& info = loader.find(PluginKind::sensor, "good");
  {
    ContextHolder c("{distance_mm: 5000}");  // schema range is 0..1000
    try {
      loader.create(info, c.ctx);
      FAIL() << "expected a ConfigError";
    } catch (const mint::sdk::ConfigError& e) {
      EXPECT_EQ(e.file(), "<test>");
      EXPECT_EQ(e.line(), 1);
      EXPECT_EQ(e.key_path(), "distance_mm");
    }
  }
  {
    ContextHolder c("{distance_mm: 5, colour: red}");
    try {
      loader.create(info, c.ctx);
      FAIL() << "expected a ConfigError";
    } catch (const mint::sdk::ConfigError& e) {
      EXPECT_EQ(e.key_path(), "colour");
    }
  }
}

TEST(PluginLoader, AFailingConstructorsMessageReachesTheLoadError) {
  PluginLoader loader({kDir});
  const auto& info = loader.find(PluginKind::sensor, "throwing");
  ContextHolder c("{distance_mm: 1}");
  EXPECT_EQ(load_error([&] { loader.create(info, c.ctx); }),
            "cell.yaml:12:7: S1: modules[0].params.sensors[2].params.port: cannot open /dev/ttyMINT9: no such device "
            "(sensor 'throwing', " +
                file("mint_sensor_throwing") + ")");
}

// A constructor that throws without a place of its own: the message is put at the `plugin:` key
// of the entry that named the plugin, with the instance, then who said it.
TEST(PluginLoader, AFailureWithoutAPlaceIsPutAtTheEntrysPluginKey) {
  PluginLoader loader({kDir});
  const auto& info = loader.find(PluginKind::sensor, "throws_plainly");
  const auto entry = mint::sdk::Params::parse(
                         "sensors:\n"
                         "  - name: S3\n"
                         "    plugin: throws_plainly\n"
                         "    params: { distance_mm: 1 }\n",
                         "cell.yaml")
                         .list("sensors")[0];
  ContextHolder c(entry.child("params"));
  EXPECT_EQ(
      load_error([&] { loader.create(info, c.ctx); }),
      "cell.yaml:3:13: S1: failed to create: cannot open /dev/ttyMINT9: no such device (sensor 'throws_plainly', " +
          file("mint_sensor_throws_plainly") + ")");
}

// Every schema problem of a block in one pass, each named with the instance.
TEST(PluginLoader, EverySchemaProblemOfABlockIsReported) {
  PluginLoader loader({kDir});
  const auto& info = loader.find(PluginKind::sensor, "good");
  ContextHolder c("{colour: red, size: 3}");  // two unknown keys, the required distance_mm missing
  try {
    loader.create(info, c.ctx);
    FAIL() << "expected a ConfigErrorList";
  } catch (const mint::sdk::ConfigErrorList& e) {
    ASSERT_EQ(e.errors().size(), 3u) << e.what();
    EXPECT_EQ(e.errors()[0].key_path(), "colour");
    EXPECT_EQ(e.errors()[1].key_path(), "size");
    EXPECT_EQ(e.errors()[2].key_path(), "distance_mm");
    const std::string first = e.errors()[0].what();
    EXPECT_EQ(first.rfind("<test>:1:2: S1: colour: unknown key (allowed here: distance_mm)", 0), 0u) << first;
    EXPECT_NE(first.find("(sensor 'good', " + file("mint_sensor_good") + ")"), std::string::npos) << first;
  }
}

TEST(PluginLoader, ACreatedObjectKeepsItsLibraryLoadedAfterTheLoaderIsGone) {
  const std::string path = file("mint_sensor_good");
  ContextHolder c("{distance_mm: 42}");
  std::optional<mint::sdk::Owned<mint::sdk::DistanceSensor>> sensor;
  {
    PluginLoader loader({kDir});
    sensor =
        mint::sdk::owned_cast<mint::sdk::DistanceSensor>(loader.create(loader.find(PluginKind::sensor, "good"), c.ctx));
  }
  ASSERT_TRUE(*sensor);
  EXPECT_TRUE(is_loaded(path));
  mint::sdk::DistanceSample s;
  EXPECT_EQ((*sensor)->sample(5, s), mint::sdk::Result::ok);  // runs code inside the library
  EXPECT_EQ(s.distance_mm, 42.0);
  EXPECT_EQ(sensor->get_deleter().library.use_count(), 1);  // the loader's cache is gone
  // Destroying the handle runs the library's destroy, then releases the library (the deleter
  // lives in the handle: Owned::reset() alone would keep the library until the handle goes).
  sensor.reset();
  EXPECT_FALSE(is_loaded(path));
}

TEST(PluginLoader, ListShowsEveryFileWithItsProblemAndShadowedDuplicates) {
  TempDir second;
  fs::copy_file(kDir / "mint_sensor_good.so", second.path / "mint_sensor_good.so");
  fs::copy_file(kDir / "mint_filter_pass.so", second.path / "mint_filter_other.so");
  PluginLoader loader({kDir, second.path / "absent", second.path});
  const auto records = loader.list();

  auto record = [&](const fs::path& f) -> const PluginRecord* {
    const auto it = std::find_if(records.begin(), records.end(), [&](const PluginRecord& r) { return r.file == f; });
    return it == records.end() ? nullptr : &*it;
  };
  std::vector<std::string> files;
  for (const auto& r : records) files.push_back(r.file.filename().string());
  const std::vector<std::string> expected_files = {
      "mint_filter_pass.so", "mint_sensor_good.so", "mint_sensor_misnamed.so", "mint_sensor_no_symbol.so",
      "mint_sensor_not_elf.so", "mint_sensor_old_string_abi.so", "mint_sensor_other_build.so",
      "mint_sensor_throwing.so", "mint_sensor_throws_plainly.so", "mint_sensor_unresolved.so",
      "mint_sensor_wrong_abi.so", "mint_sensor_wrong_kind.so", "mint_sensor_wrong_size.so",
      // then the second directory
      "mint_filter_other.so", "mint_sensor_good.so"};
  EXPECT_EQ(files, expected_files);

  const PluginRecord* good = record(kDir / "mint_sensor_good.so");
  ASSERT_NE(good, nullptr);
  EXPECT_EQ(good->problem, "");
  EXPECT_EQ(good->name, "good");
  EXPECT_EQ(good->kind, PluginKind::sensor);
  EXPECT_EQ(good->version, "1.2.3");
  EXPECT_EQ(good->sdk_version, mint::sdk::kSdkVersion);
  EXPECT_EQ(good->build_id, mint::sdk::host_build_id());
  EXPECT_EQ(good->abi_version, mint::sdk::kAbiVersion);

  const PluginRecord* shadowed = record(second.path / "mint_sensor_good.so");
  ASSERT_NE(shadowed, nullptr);
  EXPECT_EQ(shadowed->problem, (second.path / "mint_sensor_good.so").string() + ": shadowed by " +
                                   (kDir / "mint_sensor_good.so").string());

  const PluginRecord* wrong_kind = record(kDir / "mint_sensor_wrong_kind.so");
  ASSERT_NE(wrong_kind, nullptr);
  EXPECT_EQ(wrong_kind->problem, file("mint_sensor_wrong_kind") + ": is a filter plugin, expected a sensor");
  EXPECT_EQ(wrong_kind->kind, PluginKind::filter);  // what the file really holds

  const PluginRecord* renamed = record(second.path / "mint_filter_other.so");
  ASSERT_NE(renamed, nullptr);
  EXPECT_EQ(renamed->problem, (second.path / "mint_filter_other.so").string() +
                                  ": holds the plugin 'pass', expected 'other' (a plugin file must "
                                  "be named mint_filter_pass.so)");

  // Broken files keep the kind and name their file name promises, and the loader's message.
  const PluginRecord* abi = record(kDir / "mint_sensor_wrong_abi.so");
  ASSERT_NE(abi, nullptr);
  EXPECT_EQ(abi->name, "wrong_abi");
  EXPECT_EQ(abi->kind, PluginKind::sensor);
  EXPECT_EQ(abi->problem.rfind(file("mint_sensor_wrong_abi") + ": built for mint ABI 999", 0), 0u);
  const PluginRecord* not_elf = record(kDir / "mint_sensor_not_elf.so");
  ASSERT_NE(not_elf, nullptr);
  EXPECT_EQ(not_elf->problem, file("mint_sensor_not_elf") + ": cannot be loaded: invalid ELF header");

  std::size_t loadable = 0;
  for (const auto& r : records) loadable += r.problem.empty() ? 1 : 0;
  EXPECT_EQ(loadable, 4u);  // pass, good, throwing, throws_plainly (their failures show only when created)
}

TEST(PluginLoader, FirstDirectoryWinsInFind) {
  TempDir first;
  fs::copy_file(kDir / "mint_sensor_good.so", first.path / "mint_sensor_good.so");
  PluginLoader loader({first.path, kDir});
  const auto& info = loader.find(PluginKind::sensor, "good");
  EXPECT_EQ(loader.file_of(info), first.path / "mint_sensor_good.so");
}

TEST(PluginLoader, DefaultSearchPathIsExeDirThenEnvironmentThenExtraThenSiteFolder) {
  const char* old = std::getenv("MINT_PLUGIN_PATH");
  const std::string saved = old ? old : "";
  ::setenv("MINT_PLUGIN_PATH", "/opt/a::/opt/b/", 1);
  const auto path = PluginLoader::default_search_path({"/x/y", "/opt/a"});
  if (old) ::setenv("MINT_PLUGIN_PATH", saved.c_str(), 1);
  else ::unsetenv("MINT_PLUGIN_PATH");

  const fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
  const std::vector<fs::path> expected = {(exe_dir / MINT_PLUGIN_RELATIVE_DIR).lexically_normal(), "/opt/a", "/opt/b/",
                                          "/x/y", "/usr/local/lib/mint/plugins"};
  EXPECT_EQ(path, expected);
  // In the build tree the exe-relative directory is where the real plugins are built.
  EXPECT_EQ(fs::weakly_canonical(path[0]), fs::weakly_canonical(MINT_BUILD_PLUGIN_DIR));
}

TEST(PluginLoader, AMovedLoaderKeepsItsRecords) {
  PluginLoader a({kDir});
  const auto& info = a.find(PluginKind::sensor, "good");
  PluginLoader b(std::move(a));
  EXPECT_EQ(&b.find(PluginKind::sensor, "good"), &info);  // same library, not reopened
  ContextHolder c("{distance_mm: 3}");
  EXPECT_TRUE(b.create(info, c.ctx));
}

TEST(PluginLoader, CreateRefusesARecordItDidNotOpen) {
  PluginLoader a({kDir});
  PluginLoader b({kDir});
  const auto& info = a.find(PluginKind::sensor, "good");
  ContextHolder c("{distance_mm: 1}");
  EXPECT_EQ(load_error([&] { b.create(info, c.ctx); }), "plugin 'good' was not opened by this loader");
}
