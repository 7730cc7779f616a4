// What the recorder's writer thread pays per row of run.csv, for rows shaped like the paper
// experiment's (71 columns: time, counters and 0/1 flags, values held for many ticks, values that
// change every tick), and the whole path push_wait -> ring -> writer -> file for one experiment.
//  - BM_FormatRow_ToCharsEveryField: std::to_chars on every field (the recorder before the fast
//    paths; kept here as the reference).
//  - BM_FormatRow_AppendRow: Recorder::append_row (integer path, no cache).
//  - BM_FormatRow_RowFormatter: the writer's formatter (integer path + per-column cache).
//  - BM_RecorderExperimentRows: 50 417 rows through a Recorder into a temporary file, close().
#include <mint/core/recorder.hpp>

#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr std::size_t kWidth = 71;
constexpr std::size_t kExperimentRows = 50417;

// Rows whose columns behave like run.csv's: column 0 the time, then in turn a counter or flag
// (integral), a value held for 400 ticks (a pattern segment: re-formatted on change only), and a
// measurement that changes every tick.
std::vector<std::vector<double>> experiment_like_rows(std::size_t n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<std::vector<double>> rows(n, std::vector<double>(kWidth));
  for (std::size_t r = 0; r < n; ++r) {
    rows[r][0] = 0.012 * static_cast<double>(r);
    for (std::size_t c = 1; c < kWidth; ++c) {
      switch (c % 3) {
        case 0: rows[r][c] = static_cast<double>((r / 50 + c) % 3); break;
        case 1: rows[r][c] = 3.5000000000001146 + 0.25 * static_cast<double>(r / 400 + c); break;
        default: rows[r][c] = 150.0 + noise(rng); break;
      }
    }
  }
  return rows;
}

const std::vector<std::vector<double>>& sample_rows() {
  static const auto rows = experiment_like_rows(4096);
  return rows;
}

void BM_FormatRow_ToCharsEveryField(benchmark::State& state) {
  const auto& rows = sample_rows();
  std::string out;
  out.reserve(kWidth * 32);
  std::size_t r = 0;
  for (auto _ : state) {
    out.clear();
    char field[64];
    const auto& row = rows[r++ % rows.size()];
    for (std::size_t i = 0; i < kWidth; ++i) {
      if (i) out += ',';
      if (std::isnan(row[i])) continue;
      const auto [end, ec] = std::to_chars(field, field + sizeof field, row[i]);
      if (ec == std::errc()) out.append(field, end);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FormatRow_ToCharsEveryField);

void BM_FormatRow_AppendRow(benchmark::State& state) {
  const auto& rows = sample_rows();
  std::string out;
  out.reserve(kWidth * 32);
  std::size_t r = 0;
  for (auto _ : state) {
    out.clear();
    mint::core::Recorder::append_row(out, rows[r++ % rows.size()].data(), kWidth);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FormatRow_AppendRow);

void BM_FormatRow_RowFormatter(benchmark::State& state) {
  const auto& rows = sample_rows();
  mint::core::Recorder::RowFormatter formatter(kWidth);
  std::vector<char> out(formatter.max_row_chars());
  std::size_t r = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(formatter.format(out.data(), rows[r++ % rows.size()].data()));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FormatRow_RowFormatter);

void BM_RecorderExperimentRows(benchmark::State& state) {
  const auto rows = experiment_like_rows(kExperimentRows);
  std::vector<std::string> columns{"time_s"};
  for (std::size_t c = 1; c < kWidth; ++c) columns.push_back("c" + std::to_string(c));
  const auto file = std::filesystem::temp_directory_path() / "mint_recorder_bench.csv";
  for (auto _ : state) {
    mint::core::Recorder rec(file, columns);
    for (const auto& row : rows) rec.push_wait(row.data());
    rec.close();
    benchmark::DoNotOptimize(rec.rows_written());
  }
  std::filesystem::remove(file);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kExperimentRows));
}
BENCHMARK(BM_RecorderExperimentRows)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
