#include "plugin/core/yield_law.h"

#include <gtest/gtest.h>

namespace terradyn {
namespace {

TEST(YieldLaw, PlatePushedDownFeelsAlphaPTimesDepth) {
  const YieldLaw law({2e5, 4e4, 5e4, 0.3}, 1e-3);
  const Eigen::Vector3d t = law.Traction({0, 0, -1}, {0, 0, -0.1}, 0.02);
  EXPECT_NEAR(t.z(), 2e5 * 0.02, 1e-9);
  EXPECT_NEAR(t.x(), 0, 1e-12);
}

}  // namespace
}  // namespace terradyn
