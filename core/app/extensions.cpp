#include "extensions.hpp"

#include <mint/core/loader.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <set>

namespace fs = std::filesystem;

namespace mint::app {

namespace {

constexpr const char* kPrefix = "mint-";

bool is_program(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string summary_of(const fs::path& program) {
  std::ifstream in(program.string() + ".summary");
  std::string line;
  std::getline(in, line);
  return line;
}

// The package folders under each plugin directory's sibling `tools`.
std::vector<fs::path> package_dirs() {
  std::vector<fs::path> out;
  for (const auto& plugins : core::PluginLoader::default_search_path({})) {
    // Installed: <libdir>/mint/plugins beside <libdir>/mint/tools. Out of tree: a package's
    // build folder holds its plugins and, from mint_add_extension(), tools/<package>/.
    for (const fs::path& tools : {plugins.parent_path() / "tools", plugins / "tools"}) {
      std::error_code ec;
      if (!fs::is_directory(tools, ec)) continue;
      std::vector<fs::path> packages;
      for (const auto& entry : fs::directory_iterator(tools, ec))
        if (entry.is_directory()) packages.push_back(entry.path().lexically_normal());
      std::sort(packages.begin(), packages.end());
      for (auto& p : packages)
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
  }
  return out;
}

std::vector<fs::path> path_dirs() {
  std::vector<fs::path> out;
  const char* env = std::getenv("PATH");
  std::string_view rest = env ? env : "";
  while (!rest.empty()) {
    const auto colon = rest.find(':');
    const std::string dir(rest.substr(0, colon));
    if (!dir.empty() && std::find(out.begin(), out.end(), fs::path(dir)) == out.end()) out.emplace_back(dir);
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return out;
}

}  // namespace

std::vector<fs::path> extension_search_dirs() {
  std::vector<fs::path> out = package_dirs();
  for (auto& d : path_dirs()) out.push_back(std::move(d));
  return out;
}

std::vector<Extension> find_extensions() {
  std::vector<Extension> out;
  std::set<std::string> seen;
  auto scan = [&](const fs::path& dir, const std::string& package) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const std::string file = f.filename().string();
      if (file.rfind(kPrefix, 0) != 0 || f.extension() == ".summary" || !is_program(f)) continue;
      const std::string name = file.substr(std::strlen(kPrefix));
      if (name.empty() || !seen.insert(name).second) continue;
      out.push_back({name, package, f, summary_of(f)});
    }
  };
  for (const auto& d : package_dirs()) scan(d, d.filename().string());
  for (const auto& d : path_dirs()) scan(d, "PATH");
  std::sort(out.begin(), out.end(), [](const Extension& a, const Extension& b) { return a.name < b.name; });
  return out;
}

std::optional<Extension> find_extension(const std::string& name) {
  for (auto& e : find_extensions())
    if (e.name == name) return e;
  return std::nullopt;
}

int exec_extension(const Extension& e, int argc, char** argv) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) ::setenv("MINT", self.c_str(), 1);
  std::string program = e.program.string();
  std::vector<char*> args;
  args.push_back(program.data());
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(program.c_str(), args.data());
  fmt::print(std::cerr, "mint: error: cannot run {} (the '{}' command of package {}): {}\n", program, e.name, e.package,
             std::strerror(errno));
  return 1;
}

}  // namespace mint::app
