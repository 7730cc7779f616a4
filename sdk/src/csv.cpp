// The one CSV reader (csv.hpp): a strict splitter that knows the line and column of every field,
// and two tables built on it, of text cells and of numeric columns.
#include <mint/sdk/csv.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace mint::sdk {

namespace {

std::string place(const std::string& file, int line, int column) {
  std::string out = file.empty() ? std::string("<csv>") : file;
  if (line > 0) out += ":" + std::to_string(line);
  if (line > 0 && column > 0) out += ":" + std::to_string(column);
  return out;
}

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// A field without surrounding blanks and double quotes; `column` moves to its first character.
std::string_view trim(std::string_view s, int* column = nullptr) {
  std::size_t lead = 0;
  while (lead < s.size() && (blank(s[lead]) || s[lead] == '"')) ++lead;
  s.remove_prefix(lead);
  while (!s.empty() && (blank(s.back()) || s.back() == '"')) s.remove_suffix(1);
  if (column && !s.empty()) *column += static_cast<int>(lead);
  return s;
}

bool is_nan_word(std::string_view s) {
  return s.size() == 3 && std::tolower(static_cast<unsigned char>(s[0])) == 'n' &&
         std::tolower(static_cast<unsigned char>(s[1])) == 'a' && std::tolower(static_cast<unsigned char>(s[2])) == 'n';
}

// A number as std::from_chars reads it (locale-independent); a leading '+' is allowed.
bool parse_number(std::string_view s, double& v, bool& out_of_range) {
  out_of_range = false;
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = b + s.size();
  if (*b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range && p == e) {
    out_of_range = true;
    return false;
  }
  return ec == std::errc() && p == e;
}

// One record: its fields (trimmed) and where each starts.
struct Record {
  int line = 0;
  bool terminated = true;  // ended by '\n'
  std::vector<std::string_view> fields;
  std::vector<int> columns;
};

// Walks the text line by line, skipping empty and comment lines. `on_header` and `on_row`
// receive each record; the header's field count is checked for every row here, except a cut
// last line when `partial_last_row` is given (which is then set and ends the walk).
template <class OnHeader, class OnRow>
void walk(std::string_view text, const std::string& file, bool* partial_last_row, OnHeader&& on_header,
          OnRow&& on_row) {
  Record r;
  std::size_t pos = 0;
  std::size_t header_size = 0;
  bool header_done = false;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    r.terminated = nl != std::string_view::npos;
    const std::string_view line = text.substr(pos, r.terminated ? nl - pos : std::string_view::npos);
    pos = r.terminated ? nl + 1 : text.size();
    r.line = ++line_no;
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    r.fields.clear();
    r.columns.clear();
    std::size_t begin = 0;
    for (;;) {
      const std::size_t comma = line.find(',', begin);
      const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
      int column = static_cast<int>(begin) + 1;
      r.fields.push_back(trim(line.substr(begin, end - begin), &column));
      r.columns.push_back(column);
      if (comma == std::string_view::npos) break;
      begin = comma + 1;
    }
    if (!header_done) {
      for (std::size_t i = 0; i < r.fields.size(); ++i) {
        if (r.fields[i].empty()) throw CsvError(file, r.line, r.columns[i], "empty column name in the header");
        for (std::size_t j = 0; j < i; ++j)
          if (r.fields[j] == r.fields[i])
            throw CsvError(file, r.line, r.columns[i], "duplicate column '" + std::string(r.fields[i]) + "'");
      }
      header_size = r.fields.size();
      header_done = true;
      on_header(r);
      continue;
    }
    if (r.fields.size() != header_size) {
      if (partial_last_row && !r.terminated && r.fields.size() < header_size) {
        *partial_last_row = true;  // the last line of a run stopped while writing
        return;
      }
      throw CsvError(file, r.line, 1,
                     "expected " + std::to_string(header_size) + " fields (as the header), got " +
                         std::to_string(r.fields.size()));
    }
    on_row(r);
  }
  if (!header_done) throw CsvError(file, 0, 0, "empty file (no header row)");
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CsvError(file.string(), 0, 0, "cannot open for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

[[noreturn]] void no_column(const std::string& file, std::string_view name, const std::vector<std::string>& names) {
  std::string have;
  for (const auto& n : names) have += (have.empty() ? "" : ", ") + n;
  throw CsvError(file, 1, 0, "no column '" + std::string(name) + "' (columns: " + have + ")");
}

}  // namespace

CsvError::CsvError(std::string file, int line, int column, std::string problem)
    : std::runtime_error(place(file, line, column) + ": " + problem),
      file_(std::move(file)),
      problem_(std::move(problem)),
      line_(line),
      column_(column) {}

// --- CsvTable --------------------------------------------------------------------------------

std::size_t CsvTable::find(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return header.size();
}

std::size_t CsvTable::column(std::string_view name) const {
  const std::size_t i = find(name);
  if (i == header.size()) no_column(file, name, header);
  return i;
}

bool CsvTable::missing(std::size_t row, std::size_t col) const {
  const std::string& c = rows.at(row).at(col);
  return c.empty() || is_nan_word(c);
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& c = rows.at(row).at(col);
  double v = 0.0;
  bool out_of_range = false;
  if (!parse_number(c, v, out_of_range) || !std::isfinite(v))
    fail(row, col, out_of_range ? "number out of range: '" + c + "'" : "expected a finite number, got '" + c + "'");
  return v;
}

double CsvTable::number_or_nan(std::size_t row, std::size_t col) const {
  return missing(row, col) ? std::numeric_limits<double>::quiet_NaN() : number(row, col);
}

std::string CsvTable::where(std::size_t row) const {
  return place(file, row < line_numbers.size() ? line_numbers[row] : 0, 0);
}

std::string CsvTable::where(std::size_t row, std::size_t col) const {
  const int line = row < line_numbers.size() ? line_numbers[row] : 0;
  const int column = row < cell_columns.size() && col < cell_columns[row].size() ? cell_columns[row][col] : 0;
  return place(file, line, column);
}

void CsvTable::fail(std::size_t row, std::size_t col, const std::string& problem) const {
  const int line = row < line_numbers.size() ? line_numbers[row] : 0;
  const int column = row < cell_columns.size() && col < cell_columns[row].size() ? cell_columns[row][col] : 0;
  const std::string name = col < header.size() ? "column '" + header[col] + "': " : std::string();
  throw CsvError(file, line, column, name + problem);
}

CsvTable parse_csv(std::string_view text, const std::string& file_name) {
  CsvTable t;
  t.file = file_name;
  walk(
      text, file_name, nullptr,
      [&](const Record& r) {
        for (auto f : r.fields) t.header.emplace_back(f);
        t.header_columns = r.columns;
      },
      [&](const Record& r) {
        std::vector<std::string> cells;
        cells.reserve(r.fields.size());
        for (auto f : r.fields) cells.emplace_back(f);
        t.rows.push_back(std::move(cells));
        t.line_numbers.push_back(r.line);
        t.cell_columns.push_back(r.columns);
      });
  return t;
}

CsvTable read_csv(const std::filesystem::path& file) { return parse_csv(read_text(file), file.string()); }

// --- CsvColumns ------------------------------------------------------------------------------

const std::vector<double>* CsvColumns::find(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return &columns[i];
  return nullptr;
}

const std::vector<double>& CsvColumns::column(std::string_view name) const {
  if (const auto* c = find(name)) return *c;
  no_column(file, name, names);
}

CsvColumns parse_csv_columns(std::string_view text, const std::string& file_name) {
  CsvColumns t;
  t.file = file_name;
  walk(
      text, file_name, &t.dropped_partial_last_row,
      [&](const Record& r) {
        for (auto f : r.fields) t.names.emplace_back(f);
        t.columns.resize(t.names.size());
      },
      [&](const Record& r) {
        for (std::size_t i = 0; i < r.fields.size(); ++i) {
          const std::string_view f = r.fields[i];
          double v = std::numeric_limits<double>::quiet_NaN();
          bool out_of_range = false;
          if (!f.empty() && !is_nan_word(f) && !parse_number(f, v, out_of_range))
            throw CsvError(file_name, r.line, r.columns[i],
                           "column '" + t.names[i] +
                               "': " + (out_of_range ? "number out of range: '" : "expected a number, got '") +
                               std::string(f) + "'");
          t.columns[i].push_back(v);
        }
      });
  return t;
}

CsvColumns read_csv_columns(const std::filesystem::path& file) {
  return parse_csv_columns(read_text(file), file.string());
}

}  // namespace mint::sdk
