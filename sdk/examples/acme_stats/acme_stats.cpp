// mint-acme-stats: `mint acme-stats RUN_DIR [--module NAME]`, a command of the acme package. Reads
// RUN_DIR/run.csv and prints how many ticks the acme_square_stop module held (waited) and how
// many it acted (asked for the stop). An example of a package bringing its own command: it needs
// no change to mint, only a program named mint-<command> that `mint` finds (mint_add_extension).
#include <mint/sdk/csv.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

namespace {

int usage() {
  std::cerr << "usage: mint acme-stats RUN_DIR [--module NAME]   (default module: stop)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir, module = "stop";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    }
    if (a == "--module" && i + 1 < argc) module = argv[++i];
    else if (dir.empty() && a.rfind("--", 0) != 0) dir = a;
    else return usage();
  }
  if (dir.empty()) return usage();
  const std::string file = dir + "/run.csv";
  try {
    // The SDK's CSV reader: numeric columns, errors located as file:line:column.
    const mint::sdk::CsvColumns run = mint::sdk::read_csv_columns(file);
    const auto* acted = run.find(module + ".acted");
    const auto* square_run = run.find(module + ".square_run");
    if (!acted || !square_run) {
      std::cerr << "mint acme-stats: error: " << file << ":1: no columns " << module << ".acted and " << module
                << ".square_run (is '" << module << "' an acme_square_stop module? --module NAME)\n";
      return 1;
    }
    long held = 0, n_acted = 0, longest = 0;
    for (std::size_t i = 0; i < run.rows(); ++i) {
      if ((*acted)[i] == 1.0) ++n_acted;
      else ++held;
      longest = std::max(longest, static_cast<long>((*square_run)[i]));
    }
    std::printf("%s: %zu ticks: held %ld, acted %ld; longest square run %ld cycles\n", module.c_str(), run.rows(), held,
                n_acted, longest);
  } catch (const mint::sdk::CsvError& e) {
    std::cerr << "mint acme-stats: error: " << e.what() << " (a run directory of `mint run`?)\n";
    return 1;
  }
  return 0;
}
