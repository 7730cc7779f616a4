// mint-acme-stats: `mint acme-stats RUN_DIR [--module NAME]`, a command of the acme package. Reads
// the run directory with the SDK's reader (mint/sdk/run_directory.hpp) and prints how many ticks
// the acme_square_stop module held (waited) and how many it acted (asked for the stop), from
// run.csv, and how the run ended, from summary.json. An example of a package bringing its own command: it needs
// no change to mint, only a program named mint-<command> that `mint` finds (mint_add_extension).
#include <mint/sdk/run_directory.hpp>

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
  try {
    // The SDK's run directory: run.csv's numeric columns (errors located as file:line:column)
    // and summary.json's values by key.
    const mint::sdk::RunDirectory run_dir(dir);
    const mint::sdk::CsvColumns& run = run_dir.columns();
    const std::string file = run_dir.run_csv().string();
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
    std::printf("%s: %zu ticks: held %ld, acted %ld; longest square run %ld cycles; run ended: %s\n", module.c_str(),
                run.rows(), held, n_acted, longest, run_dir.summary_text({"stop_reason"}).c_str());
  } catch (const mint::sdk::CsvError& e) {
    std::cerr << "mint acme-stats: error: " << e.what() << " (a run directory of `mint run`?)\n";
    return 1;
  } catch (const mint::sdk::RunDirectoryError& e) {
    std::cerr << "mint acme-stats: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
