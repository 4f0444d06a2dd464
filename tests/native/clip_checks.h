// Checks shared by the clip tests (clips_test, data_loading_test): a clip against the take or
// the motion it should equal.
#pragma once
#include <gtest/gtest.h>

#include "motionseg/model/kinematics.h"
#include "motionseg/model/motion.h"

namespace motionseg::test {

// clip's frames are the take's frames from `start`, bit for bit.
inline void expectSameFrames(const Motion& clip, const Motion& take, int start) {
  ASSERT_EQ(clip.jointCount(), take.jointCount());
  for (int f = 0; f < clip.frameCount; ++f)
    for (int j = 0; j < clip.jointCount(); ++j) {
      ASSERT_TRUE(clip.rotation(f, j).coeffs() == take.rotation(start + f, j).coeffs()) << f << " " << j;
      ASSERT_TRUE(clip.translation(f, j) == take.translation(start + f, j)) << f << " " << j;
    }
}

// Every joint of every frameStep-th frame stands within `tolerance` (file units) of where it
// stands in `expected`.
inline void expectSamePositions(const Motion& clip, const Motion& expected, int frameStep, double tolerance) {
  ASSERT_EQ(clip.frameCount, expected.frameCount);
  Pose a, b;
  for (int f = 0; f < clip.frameCount; f += frameStep) {
    forwardKinematics(clip, f, a);
    forwardKinematics(expected, f, b);
    for (int j = 0; j < clip.jointCount(); ++j)
      ASSERT_LT((a.origins[j] - b.origins[j]).norm(), tolerance) << f << " " << j;
  }
}

}  // namespace motionseg::test
