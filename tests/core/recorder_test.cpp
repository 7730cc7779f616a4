// Recorder: header, exact round trip of doubles through the file, drops when the writer stalls,
// periodic flush, and a file that stays readable when the process is SIGKILLed.
#include <mint/core/recorder.hpp>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using mint::core::Recorder;

namespace {

fs::path temp_file(const std::string& stem) {
  return fs::temp_directory_path() / ("mint_recorder_test_" + std::to_string(::getpid()) + "_" + stem + ".csv");
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

// Lines of the file; the last one must end with '\n' (checked by the caller via `complete`).
std::vector<std::string> lines_of(const std::string& text, bool* complete = nullptr) {
  if (complete) *complete = text.empty() || text.back() == '\n';
  std::vector<std::string> lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

// A CSV field read back the way pandas would: empty = NaN.
double parse_field(const std::string& f) {
  if (f.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0;
  const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  EXPECT_TRUE(ec == std::errc() && p == f.data() + f.size()) << "unparsable field '" << f << "'";
  return v;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct FileCleanup {
  fs::path path;
  ~FileCleanup() {
    std::error_code ec;
    fs::remove(path, ec);
  }
};

}  // namespace

TEST(Recorder, WritesTheHeaderExactlyAsGiven) {
  FileCleanup f{temp_file("header")};
  {
    Recorder r(f.path, {"time_s", "tick", "perp.theta_rx_deg", "odd,name", "say \"hi\""}, 8);
    EXPECT_EQ(r.columns().size(), 5u);
  }
  EXPECT_EQ(read_text(f.path), "time_s,tick,perp.theta_rx_deg,\"odd,name\",\"say \"\"hi\"\"\"\n");
}

TEST(Recorder, DoublesSurviveTheRoundTripBitForBit) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> rows = {
      {0.0, 0.1, 1.0 / 3.0, -0.0},
      {0.012, 1e-300, 5e-324, std::numeric_limits<double>::max()},
      {0.024, nan, inf, -inf},
      {0.036, -2.5e17, 123456789.125, std::numeric_limits<double>::min()},
      {0.048, 299792458.0, -1.0, 6.02214076e23},
  };
  FileCleanup f{temp_file("roundtrip")};
  {
    Recorder r(f.path, {"time_s", "a", "b", "c"}, 64);
    for (const auto& row : rows) EXPECT_TRUE(r.push(row.data()));
    r.close();
    EXPECT_EQ(r.rows_written(), rows.size());
    EXPECT_EQ(r.rows_dropped(), 0u);
    EXPECT_EQ(r.error(), "");
  }
  bool complete = false;
  const auto lines = lines_of(read_text(f.path), &complete);
  EXPECT_TRUE(complete);
  ASSERT_EQ(lines.size(), rows.size() + 1);
  // The written forms: shortest round trip, NaN as an empty field, -0.0 keeps its sign.
  EXPECT_EQ(lines[1], "0,0.1,0.3333333333333333,-0");
  EXPECT_EQ(lines[2], "0.012,1e-300,5e-324,1.7976931348623157e+308");
  EXPECT_EQ(lines[3], "0.024,,inf,-inf");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto fields = split(lines[i + 1], ',');
    ASSERT_EQ(fields.size(), 4u) << lines[i + 1];
    for (std::size_t j = 0; j < 4; ++j) {
      const double back = parse_field(fields[j]);
      if (std::isnan(rows[i][j])) EXPECT_TRUE(std::isnan(back));
      else EXPECT_TRUE(same_bits(back, rows[i][j])) << "row " << i << " col " << j << ": " << fields[j];
    }
  }
}

TEST(Recorder, AStalledWriterMakesPushDropAndCount) {
  FileCleanup f{temp_file("drops")};
  Recorder r(f.path, {"time_s", "k"}, 4);
  r.pause_writer_for_testing(true);
  for (int k = 0; k < 10; ++k) {
    const double row[2] = {k * 12 / 1000.0, double(k)};
    EXPECT_EQ(r.push(row), k < 4) << "row " << k;  // 4 fit, the next 6 are dropped
  }
  EXPECT_EQ(r.rows_dropped(), 6u);
  r.pause_writer_for_testing(false);
  r.close();
  EXPECT_EQ(r.rows_written(), 4u);
  const double late[2] = {1.0, 1.0};
  EXPECT_FALSE(r.push(late));  // after close: dropped, counted
  EXPECT_EQ(r.rows_dropped(), 7u);
  r.close();  // idempotent
  const auto lines = lines_of(read_text(f.path));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[1], "0,0");
  EXPECT_EQ(lines[4], "0.036,3");
}

TEST(Recorder, CloseDrainsARingFullOfRowsPushedWhilePaused) {
  FileCleanup f{temp_file("drain")};
  Recorder r(f.path, {"time_s", "k"}, 1000);
  r.pause_writer_for_testing(true);
  for (int k = 0; k < 1000; ++k) {
    const double row[2] = {double(k), double(-k)};
    ASSERT_TRUE(r.push(row));
  }
  r.close();  // also releases the pause
  EXPECT_EQ(r.rows_written(), 1000u);
  const auto lines = lines_of(read_text(f.path));
  ASSERT_EQ(lines.size(), 1001u);
  EXPECT_EQ(lines[1000], "999,-999");
}

TEST(Recorder, RowsReachTheFileWithoutClose) {
  // The writer flushes on its own (every Recorder::kFlushPeriodMs): wait for it, bounded.
  FileCleanup f{temp_file("flush")};
  Recorder r(f.path, {"time_s", "x"}, 64);
  for (int k = 0; k < 3; ++k) {
    const double row[2] = {double(k), 0.5};
    ASSERT_TRUE(r.push(row));
  }
  std::size_t lines = 0;
  for (int i = 0; i < 500 && lines < 4; ++i) {  // at most 5 s
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    lines = lines_of(read_text(f.path)).size();
  }
  EXPECT_EQ(lines, 4u);
  EXPECT_EQ(r.rows_written(), 3u);
}

TEST(Recorder, AKilledRunLeavesAReadableFile) {
  FileCleanup f{temp_file("sigkill")};
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Child: record 200 rows, wait until they are written out, push more, die without cleanup.
    Recorder r(f.path, {"time_s", "k", "v"}, 1024);
    for (int k = 0; k < 200; ++k) {
      const double row[3] = {k * 0.012, double(k), 1.0 / (k + 1)};
      r.push(row);
    }
    for (int i = 0; i < 1000 && r.rows_written() < 200; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    for (int k = 200; k < 300; ++k) {
      const double row[3] = {k * 0.012, double(k), 1.0 / (k + 1)};
      r.push(row);
    }
    ::raise(SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  bool complete = false;
  const auto lines = lines_of(read_text(f.path), &complete);
  EXPECT_TRUE(complete) << "the file ends in the middle of a row";
  ASSERT_GE(lines.size(), 201u);  // header + at least the 200 rows flushed before the kill
  EXPECT_EQ(lines[0], "time_s,k,v");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto fields = split(lines[i], ',');
    ASSERT_EQ(fields.size(), 3u) << lines[i];
    EXPECT_EQ(parse_field(fields[1]), double(i - 1));
  }
}

TEST(Recorder, AFileThatCannotBeOpenedIsNamed) {
  const fs::path bad = fs::temp_directory_path() / "mint_no_such_dir_for_recorder" / "run.csv";
  try {
    Recorder r(bad, {"time_s"});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open " + bad.string() + " for writing: No such file or directory");
  }
}

TEST(Recorder, RefusesNoColumnsOrNoQueue) {
  FileCleanup f{temp_file("args")};
  EXPECT_THROW(Recorder(f.path, {}), std::invalid_argument);
  EXPECT_THROW(Recorder(f.path, {"time_s"}, 0), std::invalid_argument);
}

// record.max_bytes: the file stops growing at the limit, on a whole row; the rows after it are
// counted, push() keeps succeeding (the loop goes on) and the stop is reported once.
TEST(Recorder, StopsRecordingAtMaxBytesOnAWholeRowAndSaysItOnce) {
  FileCleanup f{temp_file("max_bytes")};
  int told = 0;
  std::string why;
  Recorder::Limits limits;
  limits.max_bytes = 1'000'000;
  limits.on_stop = [&](const std::string& w) {
    ++told;
    why = w;
  };
  Recorder r(f.path, {"time_s", "a", "b"}, 1024, limits);
  const int n = 100'000;  // ~2.3 MB of rows
  for (int k = 0; k < n; ++k) {
    const double row[3] = {k * 0.012, 1.0 / (k + 1), double(k)};
    ASSERT_TRUE(r.push_wait(row));
  }
  r.close();
  const auto size = fs::file_size(f.path);
  EXPECT_LE(size, 1'000'000u);
  EXPECT_GT(size, 1'000'000u - 64);  // stopped at the row that would have crossed it
  EXPECT_EQ(r.bytes_written(), size);
  EXPECT_TRUE(r.stopped_recording());
  EXPECT_EQ(told, 1);
  EXPECT_EQ(why, "run.csv reached record.max_bytes (1000000 bytes)");
  EXPECT_EQ(r.stop_reason(), why);
  EXPECT_EQ(r.rows_dropped(), 0u);
  EXPECT_EQ(r.rows_written() + r.rows_not_recorded(), static_cast<std::uint64_t>(n));
  const std::string text = read_text(f.path);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');  // whole rows only
  EXPECT_EQ(lines_of(text).size(), r.rows_written() + 1);
}

// Less free space than the reserve: recording stops at the first flush, before writing it.
TEST(Recorder, StopsRecordingBeforeTheDiskIsFull) {
  FileCleanup f{temp_file("free_space")};
  int told = 0;
  Recorder::Limits limits;
  limits.min_free_bytes = ~0ull / 4;  // more than any disk has free
  limits.on_stop = [&](const std::string&) { ++told; };
  Recorder r(f.path, {"time_s", "k"}, 64, limits);
  for (int k = 0; k < 500; ++k) {
    const double row[2] = {double(k), double(k)};
    ASSERT_TRUE(r.push_wait(row));
  }
  r.close();
  EXPECT_TRUE(r.stopped_recording());
  EXPECT_EQ(told, 1);
  EXPECT_NE(r.stop_reason().find("MiB kept free"), std::string::npos) << r.stop_reason();
  EXPECT_EQ(r.rows_written(), 0u);
  EXPECT_EQ(r.rows_not_recorded(), 500u);
  EXPECT_EQ(lines_of(read_text(f.path)).size(), 1u);  // the header
}

TEST(Recorder, DefaultLimitsAreAFractionOfTheFreeSpace) {
  const auto dir = fs::temp_directory_path();
  const Recorder::FreeSpace fs_now = Recorder::free_space(dir);
  ASSERT_GT(fs_now.total, 0u);
  const Recorder::Limits l = Recorder::default_limits(dir);
  EXPECT_GT(l.max_bytes, 0u);
  EXPECT_LE(l.max_bytes, fs_now.available / 2 + (64ull << 20));  // half of what was free (it moves a little)
  EXPECT_GE(l.min_free_bytes, 16ull << 20);
  EXPECT_LE(l.min_free_bytes, 1ull << 30);
}

// A row sink (mint compare's runs): every pushed row reaches it, in order, on the writer thread;
// without the file nothing is opened and the rows still count as written.
TEST(Recorder, RowSinkGetsEveryRowWithoutAFile) {
  const auto file = temp_file("sink");
  fs::remove(file);
  std::vector<double> seen;
  std::thread::id sink_thread;
  mint::core::RowSink sink;
  sink.write_file = false;
  sink.on_row = [&](const double* row) {
    seen.push_back(row[0]);
    seen.push_back(row[1]);
    sink_thread = std::this_thread::get_id();
  };
  {
    Recorder rec(file, {"time_s", "x"}, 8, {}, sink);
    for (int i = 0; i < 1000; ++i) {
      const double row[2] = {i * 0.012, -0.5 * i};
      ASSERT_TRUE(rec.push_wait(row));
    }
    rec.close();
    EXPECT_EQ(rec.rows_written(), 1000u);
    EXPECT_EQ(rec.rows_dropped(), 0u);
  }
  EXPECT_FALSE(fs::exists(file));
  ASSERT_EQ(seen.size(), 2000u);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(seen[2 * i], i * 0.012);
    EXPECT_EQ(seen[2 * i + 1], -0.5 * i);
  }
  EXPECT_NE(sink_thread, std::this_thread::get_id());
}

TEST(Recorder, RowSinkBesidesTheFile) {
  const auto file = temp_file("sink_and_file");
  std::size_t rows = 0;
  mint::core::RowSink sink;
  sink.on_row = [&](const double*) { ++rows; };
  {
    Recorder rec(file, {"time_s"}, 8, {}, sink);
    for (int i = 0; i < 10; ++i) {
      const double row[1] = {static_cast<double>(i)};
      ASSERT_TRUE(rec.push_wait(row));
    }
  }
  EXPECT_EQ(rows, 10u);
  EXPECT_EQ(split(read_text(file), '\n').size(), 12u);  // header, 10 rows, the empty rest
  fs::remove(file);
}
