// Replays the seed corpus (tests/plugins/common/rsi_codec/corpus/) through the fuzz entry, and checks each file's
// expected outcome, which its name states: <root>-<reason>-<description>.xml, e.g.
// rob-truncated-mid_number.xml must make parse_rob return RejectReason::truncated.
#include <mint/rsi/codec.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;
using mint::rsi::RejectReason;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(MINT_RSI_CORPUS_DIR))
    if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(RsiCorpus, EveryFileHasTheOutcomeItsNameStates) {
  const auto files = corpus_files();
  ASSERT_GE(files.size(), 40u) << "seed corpus missing in " << MINT_RSI_CORPUS_DIR;
  for (const auto& file : files) {
    const std::string name = file.stem().string();
    const auto first = name.find('-');
    const auto second = name.find('-', first + 1);
    ASSERT_NE(second, std::string::npos) << name << ": expected <root>-<reason>-<what>.xml";
    const std::string root = name.substr(0, first);
    const RejectReason expected = mint::rsi::reject_reason_from_string(name.substr(first + 1, second - first - 1));
    ASSERT_NE(expected, RejectReason::count_) << name << ": unknown reason in the name";
    const std::string bytes = read_all(file);
    RejectReason got = RejectReason::count_;
    if (root == "rob") {
      mint::rsi::RobFrame f;
      got = mint::rsi::parse_rob(bytes, f);
    } else if (root == "sen") {
      mint::rsi::SenFrame f;
      got = mint::rsi::parse_sen(bytes, f);
    } else {
      FAIL() << name << ": root must be rob or sen";
    }
    EXPECT_EQ(to_string(got), to_string(expected)) << file;
  }
}

// The fuzz properties (no crash, accepted packets survive format -> parse) on every file and on
// every prefix of it: a broken property traps, which fails this test.
TEST(RsiCorpus, FuzzEntryHoldsOnEveryFileAndEveryPrefix) {
  for (const auto& file : corpus_files()) {
    const std::string bytes = read_all(file);
    // A copy per prefix, so reading past the prefix is a heap overflow the sanitizers catch.
    for (std::size_t n = 0; n <= bytes.size() && n <= 600; ++n) {
      const std::vector<std::uint8_t> prefix(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
      ASSERT_EQ(LLVMFuzzerTestOneInput(prefix.data(), prefix.size()), 0) << file;
    }
  }
}

}  // namespace
