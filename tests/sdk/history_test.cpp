// The one in-flight history (mint/sdk/history.hpp): the last N values, newest at age 0, the
// newest k as one contiguous span oldest first, across the ring's wrap-around.
#include <mint/sdk/history.hpp>
#include <mint/sdk/types.hpp>

#include <gtest/gtest.h>

#include <vector>

using mint::sdk::History;

namespace {
std::vector<int> values(std::span<const int> s) { return {s.begin(), s.end()}; }
}  // namespace

TEST(History, KeepsTheLastNNewestAtAgeZero) {
  History<int, 4> h;
  EXPECT_TRUE(h.empty());
  EXPECT_EQ(h.capacity(), 4u);
  h.push(1);
  h.push(2);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(h.newest(), 2);
  EXPECT_EQ(h.ago(1), 1);
  for (int v = 3; v <= 7; ++v) h.push(v);
  EXPECT_EQ(h.size(), 4u) << "full: the oldest is overwritten";
  EXPECT_EQ(h.ago(0), 7);
  EXPECT_EQ(h.ago(3), 4);
}

TEST(History, LastIsContiguousOldestFirstAcrossTheWrap) {
  History<int, 4> h;
  EXPECT_TRUE(h.last(0).empty());
  for (int v = 1; v <= 6; ++v) {
    h.push(v);
    const std::size_t n = h.size();
    std::vector<int> want;
    for (std::size_t k = n; k > 0; --k) want.push_back(v - static_cast<int>(k) + 1);
    EXPECT_EQ(values(h.last(n)), want) << "after pushing " << v;
  }
  EXPECT_EQ(values(h.last(2)), (std::vector<int>{5, 6}));
  EXPECT_EQ(values(h.last(4)), (std::vector<int>{3, 4, 5, 6}));
}

TEST(History, ReplaceNewestIsSeenEverywhere) {
  History<int, 3> h;
  for (int v = 1; v <= 5; ++v) h.push(v);  // holds 3, 4, 5
  h.replace_newest(50);
  EXPECT_EQ(h.newest(), 50);
  EXPECT_EQ(values(h.last(3)), (std::vector<int>{3, 4, 50}));
  h.push(6);
  EXPECT_EQ(values(h.last(3)), (std::vector<int>{4, 50, 6}));
}

TEST(History, ClearForgetsButKeepsCapacity) {
  History<int, 2> h(-1);
  h.push(1);
  h.push(2);
  h.clear();
  EXPECT_TRUE(h.empty());
  h.push(3);
  EXPECT_EQ(values(h.last(1)), (std::vector<int>{3}));
}

TEST(History, PosesComposeOldestFirst) {
  using mint::sdk::Pose;
  History<Pose, 8> h(Pose::Identity());
  Pose want = Pose::Identity();
  for (int i = 0; i < 11; ++i) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(0.01 * (i + 1), mint::sdk::Vec3(i, 1, 2).normalized()).toRotationMatrix();
    p.translation() = mint::sdk::Vec3(i, -i, 0.5 * i);
    h.push(p);
    if (i >= 11 - 3) want = want * p;
  }
  Pose got = Pose::Identity();
  for (const Pose& p : h.last(3)) got = got * p;
  EXPECT_TRUE(got.isApprox(want, 0.0)) << "the same products in the same order";
}
