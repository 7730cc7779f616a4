// mint-acme-stats: `mint acme-stats RUN_DIR [--module NAME]`, a command of the acme package. Reads
// RUN_DIR/run.csv and prints how many ticks the acme_square_stop module held (waited) and how
// many it acted (asked for the stop). An example of a package bringing its own command: it needs
// no change to mint, only a program named mint-<command> that `mint` finds (mint_add_extension).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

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
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) {
    std::cerr << "mint acme-stats: error: " << file << ": cannot read it (a run directory of `mint run`)\n";
    return 1;
  }
  const auto header = split(line);
  long acted_col = -1, run_col = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == module + ".acted") acted_col = static_cast<long>(c);
    if (header[c] == module + ".square_run") run_col = static_cast<long>(c);
  }
  if (acted_col < 0 || run_col < 0) {
    std::cerr << "mint acme-stats: error: " << file << ":1: no columns " << module << ".acted and " << module
              << ".square_run (is '" << module << "' an acme_square_stop module? --module NAME)\n";
    return 1;
  }
  long ticks = 0, held = 0, acted = 0, longest = 0;
  for (long row = 2; std::getline(in, line); ++row) {
    const auto cells = split(line);
    if (cells.size() != header.size()) {
      std::cerr << "mint acme-stats: error: " << file << ":" << row << ": " << cells.size() << " cells, the header has "
                << header.size() << "\n";
      return 1;
    }
    ++ticks;
    if (std::stod(cells[static_cast<std::size_t>(acted_col)]) == 1.0) ++acted;
    else ++held;
    longest = std::max(longest, static_cast<long>(std::stod(cells[static_cast<std::size_t>(run_col)])));
  }
  std::printf("%s: %ld ticks: held %ld, acted %ld; longest square run %ld cycles\n", module.c_str(), ticks, held, acted,
              longest);
  return 0;
}
