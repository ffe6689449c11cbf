#include "sampler.hpp"

#include <gtest/gtest.h>

#include <set>

namespace vermeer {
namespace {

TEST(Sampler, SameCoordinatesSameValue) {
  const Sampler a(7), b(7);
  for (uint32_t d = 0; d < 8; ++d) EXPECT_EQ(a.get_1d(3, 4, 5, d), b.get_1d(3, 4, 5, d));
}

TEST(Sampler, EveryCoordinateMatters) {
  const Sampler s(1), t(2);
  const double v = s.get_1d(10, 20, 3, 1);
  EXPECT_NE(v, s.get_1d(11, 20, 3, 1));
  EXPECT_NE(v, s.get_1d(10, 21, 3, 1));
  EXPECT_NE(v, s.get_1d(10, 20, 4, 1));
  EXPECT_NE(v, s.get_1d(10, 20, 3, 2));
  EXPECT_NE(v, t.get_1d(10, 20, 3, 1));
  EXPECT_NE(Sampler::hash(1, 2, 0, 0, 0), Sampler::hash(2, 1, 0, 0, 0));
}

TEST(Sampler, ValuesInUnitIntervalAndRoughlyUniform) {
  const Sampler s(0);
  int buckets[10] = {};
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double v = s.get_1d(static_cast<uint32_t>(i % 317), static_cast<uint32_t>(i / 317), 0, 0);
    ASSERT_GE(v, 0.0);
    ASSERT_LT(v, 1.0);
    ++buckets[static_cast<int>(v * 10)];
  }
  for (int b : buckets) EXPECT_NEAR(b, n / 10, n / 100);  // within 10% of 10000
}

}  // namespace
}  // namespace vermeer
