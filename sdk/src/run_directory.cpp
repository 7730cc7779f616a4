// summary.json is read with yaml-cpp (JSON is YAML): the SDK has no JSON library of its own.
#include <mint/sdk/run_directory.hpp>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <optional>

namespace mint::sdk {

struct RunDirectory::Data {
  YAML::Node summary;
  std::optional<CsvColumns> columns;
};

namespace {

std::string key_path(std::initializer_list<std::string_view> keys) {
  std::string path;
  for (const auto k : keys) path += (path.empty() ? "" : ".") + std::string(k);
  return path.empty() ? "(top level)" : path;
}

std::string listed(const YAML::Node& map) {
  std::string out;
  int n = 0;
  for (const auto& kv : map) {
    if (n++ == 12) return out + ", ...";
    out += (out.empty() ? "" : ", ") + kv.first.as<std::string>();
  }
  return out.empty() ? "none" : out;
}

}  // namespace

RunDirectory::RunDirectory(std::filesystem::path dir) : dir_(std::move(dir)), data_(std::make_shared<Data>()) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir_, ec))
    throw RunDirectoryError(dir_.string() + ": no such directory (a run directory of `mint run --out DIR`?)");
  for (const auto& f : {run_csv(), summary_json()})
    if (!std::filesystem::exists(f, ec))
      throw RunDirectoryError(f.string() +
                              ": missing: not a run directory of `mint run --out DIR`, or the run "
                              "did not finish");
  try {
    data_->summary = YAML::LoadFile(summary_json().string());
  } catch (const YAML::Exception& e) {
    throw RunDirectoryError(summary_json().string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                            std::to_string(e.mark.column + 1) + ": not JSON: " + e.msg);
  }
  if (!data_->summary.IsMap()) throw RunDirectoryError(summary_json().string() + ": not a JSON object");
}

const CsvColumns& RunDirectory::columns() const {
  if (!data_->columns) data_->columns = read_csv_columns(run_csv());
  return *data_->columns;
}

namespace {

// The node at `keys`, or an undefined node; `missing` gets the first key that is not there.
YAML::Node walk(const YAML::Node& top, std::initializer_list<std::string_view> keys, std::string* missing,
                YAML::Node* parent) {
  // reset(), never `node = child`: assigning one Node to another writes into the tree.
  YAML::Node node;
  node.reset(top);
  for (const auto k : keys) {
    parent->reset(node);
    const YAML::Node& view = node;  // const lookup: never adds the key
    const YAML::Node child = view.IsMap() ? view[std::string(k)] : YAML::Node(YAML::NodeType::Undefined);
    if (!child.IsDefined()) {
      *missing = std::string(k);
      return YAML::Node(YAML::NodeType::Undefined);
    }
    node.reset(child);
  }
  return node;
}

}  // namespace

bool RunDirectory::summary_has(std::initializer_list<std::string_view> keys) const {
  std::string missing;
  YAML::Node parent;
  return walk(data_->summary, keys, &missing, &parent).IsDefined();
}

namespace {

YAML::Node require(const YAML::Node& top, const std::filesystem::path& file,
                   std::initializer_list<std::string_view> keys) {
  std::string missing;
  YAML::Node parent;
  YAML::Node node = walk(top, keys, &missing, &parent);
  if (!node.IsDefined())
    throw RunDirectoryError(file.string() + ": no key '" + missing + "' on the way to " + key_path(keys) +
                            (parent.IsMap() ? " (there: " + listed(parent) + ")" : ""));
  return node;
}

}  // namespace

double RunDirectory::summary_number(std::initializer_list<std::string_view> keys) const {
  const YAML::Node node = require(data_->summary, summary_json(), keys);
  try {
    if (node.IsScalar()) return node.as<double>();
  } catch (const YAML::Exception&) {
  }
  throw RunDirectoryError(summary_json().string() + ": " + key_path(keys) + " is not a number");
}

std::string RunDirectory::summary_text(std::initializer_list<std::string_view> keys) const {
  const YAML::Node node = require(data_->summary, summary_json(), keys);
  if (!node.IsScalar()) throw RunDirectoryError(summary_json().string() + ": " + key_path(keys) + " is not a text");
  return node.as<std::string>();
}

std::vector<std::string> RunDirectory::summary_keys(std::initializer_list<std::string_view> keys) const {
  const YAML::Node node = require(data_->summary, summary_json(), keys);
  std::vector<std::string> out;
  if (node.IsMap())
    for (const auto& kv : node) out.push_back(kv.first.as<std::string>());
  return out;
}

std::vector<RunEvent> RunDirectory::events() const {
  std::vector<RunEvent> out;
  std::ifstream in(events_jsonl());
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    try {
      const YAML::Node e = YAML::Load(line);  // a JSON object is YAML
      out.push_back({e["t_s"].as<double>(), e["level"].as<std::string>(), e["source"].as<std::string>(),
                     e["message"].as<std::string>()});
    } catch (const YAML::Exception& bad) {
      throw RunDirectoryError(events_jsonl().string() + ":" + std::to_string(n) +
                              ": not an event {t_s, level, source, message}: " + bad.msg);
    }
  }
  return out;
}

}  // namespace mint::sdk
