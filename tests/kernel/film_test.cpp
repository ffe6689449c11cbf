#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/film.hpp>

#include <gtest/gtest.h>

namespace vermeer {
namespace {

TEST(Film, MeanOfSamples) {
  Film f(4, 3);
  f.add_sample(2, 1, Rgb{1, 2, 3});
  f.add_sample(2, 1, Rgb{3, 4, 5}, 0.0);
  EXPECT_EQ(f.sample_count(2, 1), 2u);
  EXPECT_EQ(f.mean(2, 1), (Rgb{2, 3, 4}));
  EXPECT_DOUBLE_EQ(f.alpha(2, 1), 0.5);
  EXPECT_EQ(f.sample_count(0, 0), 0u);
  EXPECT_EQ(f.mean(0, 0), Rgb{0});
}

TEST(Film, VarianceOfMean) {
  Film f(1, 1);
  // Samples 1, 2, 3, 4: sample variance 5/3, variance of the mean 5/12.
  for (double v : {1.0, 2.0, 3.0, 4.0}) f.add_sample(0, 0, Rgb{v, 2 * v, 0});
  const Rgb var = f.variance_of_mean(0, 0);
  EXPECT_NEAR(var.x, 5.0 / 12.0, 1e-12);
  EXPECT_NEAR(var.y, 4 * 5.0 / 12.0, 1e-12);
  EXPECT_DOUBLE_EQ(var.z, 0.0);
}

TEST(Film, VarianceNeedsTwoSamples) {
  Film f(1, 1);
  f.add_sample(0, 0, Rgb{7});
  EXPECT_EQ(f.variance_of_mean(0, 0), Rgb{0});
}

TEST(Film, RejectsEmptySize) { EXPECT_THROW(Film(0, 5), KernelError); }

}  // namespace
}  // namespace vermeer
