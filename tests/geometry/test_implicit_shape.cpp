#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "reconsim/geometry/ImplicitShape.h"

namespace reconsim {
namespace {

using V = Eigen::Vector3d;

TEST(ImplicitShape, SphereAndCapsuleDistancesAreExact) {
  ImplicitShape s;
  s.add(Capsule{V(1, 2, 3), V(1, 2, 3), 0.5, 0.5}, 0.0);
  EXPECT_DOUBLE_EQ(s.distance(V(1, 2, 3)), -0.5);
  EXPECT_DOUBLE_EQ(s.distance(V(3, 2, 3)), 1.5);
  const Capsule c{V(0, 0, 0), V(0, 1, 0), 0.1, 0.1};
  EXPECT_NEAR(distance_to(c, V(0.3, 0.5, 0)), 0.2, 1e-15);
  EXPECT_NEAR(distance_to(c, V(0, 1.5, 0)), 0.4, 1e-15);  // past the end: the round cap
}

TEST(ImplicitShape, EllipsoidIsZeroOnItsSurfaceAndSignedOffIt) {
  const Ellipsoid e{V(0, 0, 0), V(3, 2, 1), frame_from(V(0, 1, 0), V(1, 0, 0))};
  // The first axis (radius 3) points along y, the second (2) along x, the third (1) along -z.
  EXPECT_NEAR(distance_to(e, V(0, 3, 0)), 0.0, 1e-12);
  EXPECT_NEAR(distance_to(e, V(2, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(distance_to(e, V(0, 0, -1)), 0.0, 1e-12);
  EXPECT_LT(distance_to(e, V(0, 0, 0)), 0.0);
  EXPECT_NEAR(distance_to(e, V(0, 0, 1.5)), 0.5, 1e-12);  // exact along an axis
  EXPECT_GT(distance_to(e, V(2, 2, 0)), 0.0);
}

TEST(ImplicitShape, FrameFromIsOrthonormalAndRightHanded) {
  const Eigen::Matrix3d axes = frame_from(V(1, 2, 3), V(0, 0, 1));
  EXPECT_TRUE((axes.transpose() * axes).isIdentity(1e-12));
  EXPECT_NEAR(axes.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(axes.col(0).isApprox(V(1, 2, 3).normalized()));
}

TEST(ImplicitShape, SmoothUnionFillsTheCreaseAndCarvingRemoves) {
  const Capsule a{V(-1, 0, 0), V(-1, 0, 0), 1.0, 1.0};
  const Capsule b{V(1, 0, 0), V(1, 0, 0), 1.0, 1.0};
  ImplicitShape sharp;
  sharp.add(a, 0.0);
  sharp.add(b, 0.0);
  ImplicitShape smooth;
  smooth.add(a, 0.0);
  smooth.add(b, 0.5);
  const V crease(0, 0.8, 0);  // just outside both spheres, where they meet
  EXPECT_GT(sharp.distance(crease), 0.0);
  EXPECT_LT(smooth.distance(crease), sharp.distance(crease));
  // Far from the crease the blend changes nothing.
  EXPECT_DOUBLE_EQ(smooth.distance(V(-2.5, 0, 0)), sharp.distance(V(-2.5, 0, 0)));
  ImplicitShape carved = sharp;
  carved.subtract(Capsule{V(1, 0, 0), V(1, 0, 0), 0.5, 0.5}, 0.0);
  EXPECT_GT(carved.distance(V(1, 0, 0)), 0.0);  // the hollow is outside the solid
  EXPECT_LT(carved.distance(V(-1, 0, 0)), 0.0);
}

TEST(ImplicitShape, BoundsHoldTheSolid) {
  ImplicitShape s;
  s.add(Ellipsoid{V(0, 0, 0), V(3, 2, 1), frame_from(V(1, 1, 0), V(0, 0, 1))}, 0.0);
  s.add(Capsule{V(0, 0, 0), V(0, 0, 5), 0.5, 0.25}, 0.2);
  V low;
  V high;
  s.bounds(low, high);
  for (double x = -4; x <= 4; x += 0.25) {
    for (double y = -4; y <= 4; y += 0.25) {
      for (double z = -2; z <= 6; z += 0.25) {
        const V p(x, y, z);
        if (s.distance(p) < 0.0) {
          EXPECT_TRUE((p.array() >= low.array()).all() && (p.array() <= high.array()).all())
              << p.transpose();
        }
      }
    }
  }
}

}  // namespace
}  // namespace reconsim
