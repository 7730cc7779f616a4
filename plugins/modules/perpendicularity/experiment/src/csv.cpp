// A strict reader: a malformed row is an error with its line and column, never a silent zero.
#include <mint/experiment/csv.hpp>

#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>

namespace mint::experiment {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(const std::string& file, std::size_t line, std::size_t column,
                       const std::string& what) {
  throw CsvError(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
}

double parse_field(std::string_view field, const std::string& file, std::size_t line,
                   std::size_t column) {
  const std::string_view f = trim(field);
  if (f.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const char* b = f.data();
  const char* e = b + f.size();
  if (*b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range) fail(file, line, column, "number out of range: '" + std::string(f) + "'");
  if (ec != std::errc() || p != e) fail(file, line, column, "expected a number, got '" + std::string(f) + "'");
  return v;
}

// Splits one line at commas; `starts` receives each field's 1-based column.
void split(std::string_view line, std::vector<std::string_view>& fields, std::vector<std::size_t>& starts) {
  fields.clear();
  starts.clear();
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    starts.push_back(begin + 1);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(begin));
      return;
    }
    fields.push_back(line.substr(begin, comma - begin));
    begin = comma + 1;
  }
}

}  // namespace

const std::vector<double>* CsvTable::find(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return &columns[i];
  return nullptr;
}

const std::vector<double>& CsvTable::column(std::string_view name) const {
  if (const auto* c = find(name)) return *c;
  std::string have;
  for (const auto& n : names) have += (have.empty() ? "" : ", ") + n;
  throw CsvError("no column '" + std::string(name) + "' (columns: " + have + ")");
}

CsvTable parse_csv(std::string_view text, const std::string& file_name) {
  CsvTable table;
  std::vector<std::string_view> fields;
  std::vector<std::size_t> starts;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  bool header_done = false;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const bool terminated = nl != std::string_view::npos;
    const std::string_view line = text.substr(pos, terminated ? nl - pos : std::string_view::npos);
    pos = terminated ? nl + 1 : text.size();
    ++line_no;
    if (trim(line).empty()) continue;
    split(line, fields, starts);
    if (!header_done) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string name(trim(fields[i]));
        if (name.empty()) fail(file_name, line_no, starts[i], "empty column name in the header");
        if (table.find(name)) fail(file_name, line_no, starts[i], "duplicate column '" + name + "'");
        table.names.push_back(name);
        table.columns.emplace_back();
      }
      header_done = true;
      continue;
    }
    if (fields.size() != table.names.size()) {
      // The last line of a run that was stopped while writing: keep what is complete.
      if (!terminated && fields.size() < table.names.size()) {
        table.dropped_partial_last_row = true;
        break;
      }
      fail(file_name, line_no, 1, "expected " + std::to_string(table.names.size()) +
                                      " fields, got " + std::to_string(fields.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i)
      table.columns[i].push_back(parse_field(fields[i], file_name, line_no, starts[i]));
  }
  if (!header_done) throw CsvError(file_name + ": empty file (no header row)");
  return table;
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CsvError(file.string() + ": cannot open for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_csv(buffer.str(), file.string());
}

}  // namespace mint::experiment
