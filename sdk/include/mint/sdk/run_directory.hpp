#pragma once
// A finished run's directory as `mint run --out DIR` writes it: run.csv (one row a tick) and
// summary.json (the run's figures and every plugin's report()). The one reader for the commands
// a package ships (`mint acme-stats RUN_DIR`) and for tools that compare runs. Off the cycle: it
// allocates and throws.
//
// events.jsonl (optional) holds the run's events, one JSON object a line (events()).
//
// Example, compiled by the test docs.snippets (in a function):
//   const mint::sdk::RunDirectory run("runs/acme");
//   const std::vector<double>& acted = run.columns().column("stop.acted");
//   const double valid = run.summary_number({"plugins", "perp", "S1.samples_valid"});
//   const std::string why = run.summary_text({"stop_reason"});
//
// A plugin's report() lands in summary.json under plugins.<instance>; a module's sensors report
// under their module, as "<sensor>.<key>" (plugins.perp."S1.samples_valid").
#include <mint/sdk/csv.hpp>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mint::sdk {

// One line of events.jsonl: an event of the run (the robot's link, a fault, an interlock's hold,
// what a plugin posted through CreateContext::events), its message as the log prints it.
struct RunEvent {
  double t_s = 0;      // the event's stamp, s
  std::string level;   // debug, info, warn, error
  std::string source;  // instance name ("core" for the core's own)
  std::string message;
};

// A folder that is not a run directory, or a summary.json key that is not there; the message
// names the file and the key.
class RunDirectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunDirectory {
 public:
  // Reads summary.json; throws RunDirectoryError when the folder, run.csv or summary.json is
  // missing or summary.json is not JSON.
  explicit RunDirectory(std::filesystem::path dir);

  const std::filesystem::path& dir() const noexcept { return dir_; }
  std::filesystem::path run_csv() const { return dir_ / "run.csv"; }
  std::filesystem::path summary_json() const { return dir_ / "summary.json"; }

  // run.csv's columns as numbers, read on first use (CsvError located file:line:column).
  const CsvColumns& columns() const;

  // A value of summary.json by its keys from the top. Throws RunDirectoryError naming the key
  // path and the keys that are there.
  bool summary_has(std::initializer_list<std::string_view> keys) const;
  double summary_number(std::initializer_list<std::string_view> keys) const;
  std::string summary_text(std::initializer_list<std::string_view> keys) const;
  // The keys of an object in summary.json ({} : the top level).
  std::vector<std::string> summary_keys(std::initializer_list<std::string_view> keys = {}) const;

  // events.jsonl, in order; empty when the run has none (or a mint before it wrote one). A line
  // that is not such an object throws RunDirectoryError naming the file and the line.
  std::filesystem::path events_jsonl() const { return dir_ / "events.jsonl"; }
  std::vector<RunEvent> events() const;

 private:
  struct Data;
  std::filesystem::path dir_;
  std::shared_ptr<Data> data_;
};

}  // namespace mint::sdk
