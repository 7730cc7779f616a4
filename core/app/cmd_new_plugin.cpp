// mint new-plugin KIND NAME: writes a ready plugin project (CMakeLists.txt, source, README with
// the datasheet table to fill in, a contract test) into ./NAME or --dir, built against an
// installed mint with find_package(mint). Every kind; the sensor and module skeletons are here,
// the others in new_plugin_kinds.cpp.
#include "commands.hpp"
#include "new_plugin_kinds.hpp"

#include <mint/sdk/version.hpp>

#include <fmt/core.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace mint::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kCMakeLists = R"(# @NAME@: a mint @KIND@ plugin, built against an installed mint.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/opt/mint && cmake --build build
#   MINT_PLUGIN_PATH=$PWD/build mint plugins
#   mint plugin-check build/mint_@KIND@_@NAME@.so
cmake_minimum_required(VERSION 3.25)
project(@NAME@ VERSION 0.1.0 LANGUAGES CXX)

find_package(mint @SDK_MAJOR_MINOR@ REQUIRED)
mint_add_plugin(@NAME@ KIND @KIND@ SOURCES @NAME@.cpp)

# The SDK's contract test for this kind (GoogleTest), with the plugin compiled in.
find_package(GTest)
if(GTest_FOUND)
  enable_testing()
  add_executable(@NAME@_contract_test test/@NAME@_contract_test.cpp @NAME@.cpp)
  target_link_libraries(@NAME@_contract_test PRIVATE mint::testkit GTest::gtest GTest::gtest_main)
  add_test(NAME @NAME@_contract_test COMMAND @NAME@_contract_test)
endif()
)";

constexpr const char* kSensorSource =
    R"(// @NAME@: the datasheet model of <vendor, device> (README.md has the figures and their sources).
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/sensor.hpp>
#include <mint/sdk/sources.hpp>

#include <cmath>
#include <cstdint>
#include <memory>

namespace @NAME@ {

using namespace mint::sdk;

// Datasheet figures: fill in from README.md's table.
constexpr double kRangeNearMm = 30.0;
constexpr double kRangeFarMm = 300.0;
constexpr double kResolutionMm = 0.005;
constexpr double kResponseTimeMs = 1.0;

class @CLASS@ final : public DistanceSensor {
 public:
  // Every parameter is declared here: the host refuses any other key before creating the plugin.
  static constexpr ParamSpec kParams[] = {
      {"source", ParamType::any, true, "", nullptr, "raw distance: sim | {kind: fixed, distance_mm} | {kind: replay, file, column}"},
      {"noise_std_mm", ParamType::number, false, "mm", "0.01", "repeatability, one standard deviation", 0.0, 10.0},
  };

  // Configure here (read parameters, allocate); a ConfigError names the file, line and key.
  explicit @CLASS@(const CreateContext& ctx)
      : source_(make_source(ctx.params.child("source"), ctx)),
        noise_std_mm_(ctx.params.number("noise_std_mm")),
        state_(ctx.seed | 1u) {}

  SensorSpec spec() const noexcept override {
    SensorSpec s;
    s.range_near_mm = kRangeNearMm;
    s.range_far_mm = kRangeFarMm;
    s.resolution_mm = kResolutionMm;
    s.noise_std_mm = noise_std_mm_;
    s.response_time_ms = kResponseTimeMs;
    s.max_sample_time_us = 50.0;
    return s;
  }

 protected:
  Result on_mount(const SensorMount& m) override { return source_->mount(m); }

  // The cycle: no allocation, no lock, no exception, no blocking beyond max_sample_time_us.
  Result on_sample(TimeNs now_ns, DistanceSample& out) override {
    out = DistanceSample{kNaN, kNaN, now_ns, Validity::no_signal};
    SourceReading r;
    if (failed(source_->read(now_ns, r))) return Result::no_data;
    if (std::isnan(r.distance_mm)) {  // no target along the beam
      out.status = Validity::above_range;
      return Result::out_of_range;
    }
    if (r.distance_mm < kRangeNearMm || r.distance_mm > kRangeFarMm) {
      out.status = r.distance_mm < kRangeNearMm ? Validity::below_range : Validity::above_range;
      return Result::out_of_range;
    }
    double d = r.distance_mm;
    if (r.is_model_input) d = std::round((d + noise_std_mm_ * gaussian()) / kResolutionMm) * kResolutionMm;
    out.distance_mm = d;
    out.variance_mm2 = noise_std_mm_ * noise_std_mm_ + kResolutionMm * kResolutionMm / 12.0;
    out.status = Validity::valid;
    return Result::ok;
  }

 private:
  // xorshift64* and Box-Muller: deterministic per seed, no allocation.
  double uniform() noexcept {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return (static_cast<double>((state_ * 2685821657736338717ull) >> 11) + 0.5) * 0x1.0p-53;
  }
  double gaussian() noexcept { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(6.283185307179586 * uniform()); }

  std::unique_ptr<DistanceSource> source_;
  double noise_std_mm_;
  std::uint64_t state_;
};

}  // namespace @NAME@

MINT_PLUGIN(@NAME@::@CLASS@, "@NAME@", "0.1.0", "<one line: vendor, device, range>")
)";

constexpr const char* kSensorTest =
    R"(// The SDK's sensor contract against @NAME@ (compiled into this test: no loader needed).
#include <mint/testkit/local_host.hpp>
#include <mint/testkit/sensor_contract.hpp>

#include <gtest/gtest.h>

#include <string>

extern "C" const mint::sdk::PluginInfo* mint_plugin_info();

TEST(@CLASS@, MeetsTheSensorContract) {
  mint::testkit::LocalHost host;
  int n = 0;
  mint::testkit::check_sensor_contract([&](double d) {
    // Appended, not "literal" + string: GCC 12 warns (-Wrestrict, a false positive) on the latter.
    std::string params = "{source: {kind: fixed, distance_mm: ";
    params += std::to_string(d);
    params += "}}";
    std::string name = "S";
    name += std::to_string(n++);
    return host.make<mint::sdk::DistanceSensor>(*mint_plugin_info(), params, name);
  });
}
)";

constexpr const char* kSensorReadme = R"(# @NAME@ — <vendor, device>

A mint distance-sensor plugin: the datasheet model of <device>.

## Datasheet (fill in; every figure with its source)
| figure | value | unit | source |
|---|---|---|---|
| measuring range, near | 30 | mm | <datasheet, page> |
| measuring range, far | 300 | mm | |
| resolution | 0.005 | mm | |
| repeatability (1 sigma) | 0.01 | mm | |
| linearity | | mm | |
| response time | 1 | ms | |
| out-of-range signal | | | <what the device outputs: below range / no target> |
| output scaling | | | <e.g. 4..20 mA over the range> |

## Parameters
| key | type | unit | required | meaning |
|---|---|---|---|---|
| `source` | sim / map | | yes | `sim`, `{kind: fixed, distance_mm}` or `{kind: replay, file, column}` |
| `noise_std_mm` | number 0..10 | mm | no (0.01) | repeatability used by the model |

## Build, check, use
```sh
cmake -S . -B build -DCMAKE_PREFIX_PATH=/opt/mint && cmake --build build
(cd build && ctest)                                  # the SDK's sensor contract
mint plugin-check build/mint_sensor_@NAME@.so          # the same checks, from the mint command
MINT_PLUGIN_PATH=$PWD/build mint plugins
```
In a config: `sensors: [ { name: S1, plugin: @NAME@, pose: {xyz_mm: [0, 0, 0]}, params: { source: sim } } ]`.
)";

constexpr const char* kModuleSource = R"(// @NAME@: <what this module does for the end-effector>.
#include <mint/sdk/module.hpp>
#include <mint/sdk/plugin.hpp>

#include <string>

namespace @NAME@ {

using namespace mint::sdk;

class @CLASS@ final : public Module {
 public:
  // Every parameter is declared here: the host refuses any other key before creating the plugin.
  static constexpr ParamSpec kParams[] = {
      {"gain", ParamType::number, true, "", nullptr, "an example parameter", 0.0, 1.0},
  };

  // Configure here (read parameters, add channels, create sub-plugins through ctx.factory).
  explicit @CLASS@(const CreateContext& ctx)
      : channels_(ctx.channels),
        gain_(ctx.params.number("gain")),
        ch_state_(ctx.channels.add(std::string(ctx.instance_name) + ".state")) {}

 protected:
  Result on_activate() override { return Result::ok; }
  Result on_deactivate() override { return Result::ok; }

  // The degrees of freedom this module commands, named in out.pivot (docs/architecture.md,
  // "Several modules"): the core refuses a second module claiming one of them and removes
  // whatever this module commands outside them. E.g. {Dof::z} for a feed along a tool axis.
  DofSet on_claims() const override { return DofSet::none(); }

  // The cycle: no allocation, no lock, no exception. Without a valid robot state: command nothing.
  Result on_update(const CycleContext& ctx, ModuleOutput& out) override {
    out = ModuleOutput{};
    out.pivot = Pose::Identity();  // the frame the claims are named in (here: the flange)
    if (!ctx.robot || !ctx.robot->valid) return Result::no_data;
    out.state = ModuleState::holding;
    channels_.set(ch_state_, static_cast<double>(out.state));
    (void)gain_;
    return Result::ok;
  }

 private:
  Channels& channels_;
  double gain_;
  ChannelId ch_state_;
};

}  // namespace @NAME@

MINT_PLUGIN(@NAME@::@CLASS@, "@NAME@", "0.1.0", "<one line: what it does>")
)";

constexpr const char* kModuleTest =
    R"(// The SDK's module contract against @NAME@ (compiled into this test: no loader needed).
#include <mint/testkit/local_host.hpp>
#include <mint/testkit/module_contract.hpp>

#include <gtest/gtest.h>

extern "C" const mint::sdk::PluginInfo* mint_plugin_info();

TEST(@CLASS@, MeetsTheModuleContract) {
  mint::testkit::LocalHost host;
  mint::testkit::check_module_contract(
      {[&] { return host.make<mint::sdk::Module>(*mint_plugin_info(), "{gain: 0.5}", "m"); }, &host.channels, "m"});
}
)";

constexpr const char* kModuleReadme = R"(# @NAME@ — <what it does>

A mint module plugin.

## Parameters
| key | type | unit | required | meaning |
|---|---|---|---|---|
| `gain` | number 0..1 | | yes | an example parameter |

## Channels
`<instance>.state` (sdk::ModuleState as a number).

## Build, check, use
```sh
cmake -S . -B build -DCMAKE_PREFIX_PATH=/opt/mint && cmake --build build
(cd build && ctest)                                  # the SDK's module contract
MINT_PLUGIN_PATH=$PWD/build mint plugins
```
In a config: `modules: [ ..., { name: m, plugin: @NAME@, params: { gain: 0.5 } } ]`.
)";

std::string class_name(const std::string& snake) {
  std::string out;
  bool up = true;
  for (char c : snake) {
    if (c == '_') {
      up = true;
      continue;
    }
    out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    up = false;
  }
  return out;
}

std::string fill(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    const std::string marker = "@" + key + "@";
    for (auto pos = text.find(marker); pos != std::string::npos; pos = text.find(marker, pos + value.size()))
      text.replace(pos, marker.size(), value);
  }
  return text;
}

bool valid_name(const std::string& n) {
  if (n.empty() || !std::islower(static_cast<unsigned char>(n[0]))) return false;
  for (char c : n)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  return true;
}

struct NewPluginArgs {
  std::string kind, name, dir;
  bool force = false;
};

int run_new_plugin(const NewPluginArgs& a) {
  if (!valid_name(a.name)) {
    fmt::print(stderr, "mint: error: plugin name '{}': use lower case letters, digits and _ (starting with a letter)\n",
               a.name);
    return kExitConfigError;
  }
  const char* source = nullptr;
  const char* test = nullptr;
  const char* readme = nullptr;
  if (a.kind == "sensor") {
    source = kSensorSource, test = kSensorTest, readme = kSensorReadme;
  } else if (a.kind == "module") {
    source = kModuleSource, test = kModuleTest, readme = kModuleReadme;
  } else if (const PluginTemplate* t = kind_template(a.kind)) {
    source = t->source, test = t->test, readme = t->readme;
  } else {
    fmt::print(stderr, "mint: error: new-plugin: unknown kind '{}'\n", a.kind);
    return kExitConfigError;
  }
  const fs::path dir = a.dir.empty() ? fs::path(a.name) : fs::path(a.dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec) && !a.force) {
    fmt::print(stderr, "mint: error: {} exists and is not empty (use --force to write into it)\n", dir.string());
    return kExitConfigError;
  }
  const std::map<std::string, std::string> values{
      {"NAME", a.name},
      {"CLASS", class_name(a.name)},
      {"KIND", a.kind},
      {"SDK_MAJOR_MINOR", std::to_string(MINT_SDK_VERSION_MAJOR) + "." + std::to_string(MINT_SDK_VERSION_MINOR)}};
  const std::pair<fs::path, const char*> files[] = {{"CMakeLists.txt", kCMakeLists},
                                                    {a.name + ".cpp", source},
                                                    {"README.md", readme},
                                                    {fs::path("test") / (a.name + "_contract_test.cpp"), test}};
  fs::create_directories(dir / "test", ec);
  if (ec) {
    fmt::print(stderr, "mint: error: cannot create {}: {}\n", dir.string(), ec.message());
    return kExitFailure;
  }
  for (const auto& [rel, text] : files) {
    std::ofstream out(dir / rel);
    out << fill(text, values);
    if (!out) {
      fmt::print(stderr, "mint: error: cannot write {}\n", (dir / rel).string());
      return kExitFailure;
    }
    fmt::print("wrote {}\n", (dir / rel).string());
  }
  fmt::print(
      "\nnext:\n  cmake -S {0} -B {0}/build -DCMAKE_PREFIX_PATH=<mint install prefix>\n"
      "  cmake --build {0}/build\n  mint plugin-check {0}/build/mint_{1}_{2}.so\n",
      dir.string(), a.kind, a.name);
  return kExitOk;
}

}  // namespace

void add_new_plugin_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("new-plugin", "write a ready plugin project of any kind to start from");
  auto a = std::make_shared<NewPluginArgs>();
  cmd->add_option("kind", a->kind, "sensor | filter | estimator | compensator | robot | module | world")
      ->required()
      ->check(CLI::IsMember({"sensor", "module", "filter", "estimator", "compensator", "robot", "world"}));
  cmd->add_option("name", a->name, "the plugin's name, e.g. acme_laser")->required();
  cmd->add_option("--dir", a->dir, "where to write it (default ./NAME)");
  cmd->add_flag("--force", a->force, "write into a non-empty directory");
  cmd->callback([&action, a] { action = [a] { return run_new_plugin(*a); }; });
}

}  // namespace mint::app
