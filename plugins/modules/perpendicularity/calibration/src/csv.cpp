#include <mint/calibration/csv.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mint::calibration {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\"\r");
  const auto e = s.find_last_not_of(" \t\"\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char ch : line) {
    if (ch == ',') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell.push_back(ch);
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

bool skippable(const std::string& line) {
  const std::string t = trim(line);
  return t.empty() || t[0] == '#';
}

}  // namespace

std::string CsvTable::where(std::size_t row) const {
  return file + ":" + std::to_string(row < line_numbers.size() ? line_numbers[row] : 0);
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string have;
  for (const auto& h : header) have += (have.empty() ? "" : ", ") + h;
  throw CalibrationError(file + ":1: no column '" + name + "' (the header has: " + have + ")");
}

bool CsvTable::missing(std::size_t row, std::size_t col) const {
  std::string c = rows.at(row).at(col);
  std::transform(c.begin(), c.end(), c.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return c.empty() || c == "nan";
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& c = rows.at(row).at(col);
  char* end = nullptr;
  const double v = std::strtod(c.c_str(), &end);
  if (c.empty() || end != c.c_str() + c.size() || !std::isfinite(v))
    throw CalibrationError(where(row) + ": column '" + header.at(col) + "': '" + c +
                           "' is not a finite number");
  return v;
}

CsvTable parse_csv(const std::string& text, const std::string& file_name) {
  CsvTable t;
  t.file = file_name;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (skippable(line)) continue;
    if (t.header.empty()) {
      t.header = split(line);
      continue;
    }
    auto cells = split(line);
    if (cells.size() != t.header.size())
      throw CalibrationError(file_name + ":" + std::to_string(line_no) + ": " +
                             std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(t.header.size()));
    t.rows.push_back(std::move(cells));
    t.line_numbers.push_back(line_no);
  }
  if (t.header.empty()) throw CalibrationError(file_name + ": empty (expected a header row)");
  return t;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CalibrationError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_csv(ss.str(), path);
}

}  // namespace mint::calibration
