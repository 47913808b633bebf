// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/feat/delta.h"

#include "../test_util.h"

namespace glossa::feat {
namespace {

TEST(ApplyWindows, PaperWindowsWithReplicatedEdges) {
  // One channel: x = 1, 4, 9, 16.
  std::vector<float> x = {1, 4, 9, 16};
  std::vector<float> y = apply_windows(x, 1, io::default_windows());
  ASSERT_EQ(y.size(), 12u);
  // t=0: x[-1] = x[0] = 1.  dx = 0.5*4 - 0.5*1 = 1.5; d2x = 4 - 2 + 1 = 3
  EXPECT_FLOAT_EQ(y[0], 1);
  EXPECT_FLOAT_EQ(y[1], 1.5f);
  EXPECT_FLOAT_EQ(y[2], 3);
  // t=1: dx = 0.5*9 - 0.5*1 = 4; d2x = 9 - 8 + 1 = 2
  EXPECT_FLOAT_EQ(y[4], 4);
  EXPECT_FLOAT_EQ(y[5], 2);
  // t=3: x[4] = x[3] = 16. dx = 0.5*16 - 0.5*9 = 3.5; d2x = 16 - 32 + 9 = -7
  EXPECT_FLOAT_EQ(y[10], 3.5f);
  EXPECT_FLOAT_EQ(y[11], -7);
}

TEST(ApplyWindows, BlocksAreStaticThenDeltaThenAcceleration) {
  std::vector<float> x = {1, 10, 2, 20, 3, 30};  // 3 frames, 2 channels
  std::vector<float> y = apply_windows(x, 2, io::default_windows());
  ASSERT_EQ(y.size(), 18u);
  EXPECT_FLOAT_EQ(y[6 + 0], 2);   // frame 1 static c0
  EXPECT_FLOAT_EQ(y[6 + 1], 20);  // frame 1 static c1
  EXPECT_FLOAT_EQ(y[6 + 2], 1);   // frame 1 delta c0
  EXPECT_FLOAT_EQ(y[6 + 3], 10);  // frame 1 delta c1
  EXPECT_FLOAT_EQ(y[6 + 4], 0);   // frame 1 accel c0
}

TEST(ApplyWindows, WideWindowsAndOneFrame) {
  std::vector<float> x = {5};
  io::Window w{{1, 2, 3, 4, 5}};
  std::vector<float> y = apply_windows(x, 1, {w});
  EXPECT_FLOAT_EQ(y[0], 75);  // every tap sees the single frame
  EXPECT_THROW(apply_windows(std::vector<float>{1, 2, 3}, 2, {w}), Error);
}

}  // namespace
}  // namespace glossa::feat
