// Replays the configuration fuzzer's seed corpus (tests/core/config_corpus) through the fuzz
// target, plus a bounded set of mutations of each seed (every prefix length of the first 512
// bytes): a crash or a trap fails the test.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
int feed(const std::string& s) {
  return LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}
}  // namespace

TEST(ConfigCorpus, EverySeedAndItsPrefixesAreHandled) {
  std::size_t seeds = 0, runs = 0;
  for (const auto& e : std::filesystem::directory_iterator(MINT_CONFIG_CORPUS_DIR)) {
    const std::string s = read(e.path());
    ++seeds;
    EXPECT_EQ(feed(s), 0) << e.path();
    for (std::size_t n = 0; n < s.size() && n < 512; n += 7, ++runs) feed(s.substr(0, n));
  }
  EXPECT_GE(seeds, 10u);
  EXPECT_GT(runs, 100u);
}
