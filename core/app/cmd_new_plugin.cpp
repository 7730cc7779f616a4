// mint new-plugin KIND NAME: writes a ready plugin project (CMakeLists.txt, source, README with
// the figures to fill in, a contract test) into ./NAME or --dir, built against an installed mint
// with find_package(mint). The files are the skeletons of sdk/templates (plugin_templates.hpp)
// with the markers filled in.
#include "commands.hpp"
#include "plugin_templates.hpp"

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

std::string_view template_text(const std::string& path) {
  for (const TemplateFile& f : plugin_templates())
    if (f.path == path) return f.text;
  return {};
}

std::string fill(std::string_view templ, const std::map<std::string, std::string>& values) {
  std::string text(templ);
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
  const std::string_view source = template_text(a.kind + "/plugin.cpp.in");
  const std::string_view test = template_text(a.kind + "/contract_test.cpp.in");
  const std::string_view readme = template_text(a.kind + "/README.md.in");
  if (source.empty() || test.empty() || readme.empty()) {
    fmt::print(stderr, "mint: error: new-plugin: no skeleton for the kind '{}'\n", a.kind);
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
      {"SDK_MAJOR_MINOR", std::to_string(MINT_SDK_VERSION_MAJOR) + "." + std::to_string(MINT_SDK_VERSION_MINOR)},
      // A sensor is built on the SDK's datasheet model (mint::sensor_model).
      {"LIBRARIES", a.kind == "sensor" ? " LIBRARIES mint::sensor_model" : ""},
      {"TEST_LIBRARIES", a.kind == "sensor" ? " mint::sensor_model mint::alloc_counter" : ""}};
  const std::pair<fs::path, std::string_view> files[] = {{"CMakeLists.txt", template_text("CMakeLists.txt.in")},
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
