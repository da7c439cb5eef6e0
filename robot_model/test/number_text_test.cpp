// Tests robot_model/number_text.h: numbers read as numbers, and back as the same double.

#include "robot_model/number_text.h"

#include <gtest/gtest.h>

#include <string>

namespace hexapod {
namespace {

TEST(NumberTextTest, ShortestTextThatReadsBack) {
  EXPECT_EQ(NumberText(0.5), "0.5");
  EXPECT_EQ(NumberText(50), "50");
  EXPECT_EQ(NumberText(2), "2");
  EXPECT_EQ(NumberText(1e-6), "1e-06");
  EXPECT_EQ(NumberText(-0.25), "-0.25");
  for (double v : {0.1, 1.0 / 3.0, 123456.789, 6.02e23}) EXPECT_EQ(std::stod(NumberText(v)), v);
}

}  // namespace
}  // namespace hexapod
