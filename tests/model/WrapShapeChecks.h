// Checks the wrap-shape tests share: a solution's derivatives against central
// finite differences of the shape itself, and the tangency of a straight piece.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::test {

using ShapeCall = std::function<wrap::WrapSolution(const Eigen::Vector3d&, const Eigen::Vector3d&)>;

// Compares dr1, dr2 and darc of shape(p1, p2) with central differences of step h in
// each of the six inputs, to `tolerance` (relative to the larger of 1 and the
// difference quotient, which is metres per metre). Fails when a
// stencil point changes the wrap's code, side or number of chords: the difference
// would then straddle a step and say nothing about the derivative.
inline void expect_derivatives_match(const ShapeCall& shape, const Eigen::Vector3d& p1,
                                     const Eigen::Vector3d& p2, double h, double tolerance,
                                     const std::string& label) {
  const wrap::WrapSolution base = shape(p1, p2);
  ASSERT_TRUE(base.wraps()) << label;
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d a1 = p1, a2 = p2, b1 = p1, b2 = p2;
    if (k < 3) {
      a1[k] += h, b1[k] -= h;
    } else {
      a2[k - 3] += h, b2[k - 3] -= h;
    }
    const wrap::WrapSolution plus = shape(a1, a2), minus = shape(b1, b2);
    ASSERT_EQ(plus.code, base.code) << label << " input " << k;
    ASSERT_EQ(minus.code, base.code) << label << " input " << k;
    ASSERT_EQ(plus.far_side, base.far_side) << label << " input " << k;
    ASSERT_EQ(plus.pieces, base.pieces) << label << " input " << k;
    ASSERT_EQ(minus.pieces, base.pieces) << label << " input " << k;
    const Eigen::Vector3d fd1 = (plus.r1 - minus.r1) / (2 * h);
    const Eigen::Vector3d fd2 = (plus.r2 - minus.r2) / (2 * h);
    const double fda = (plus.arc - minus.arc) / (2 * h);
    const auto tol = [&](double x) { return tolerance * std::max(1.0, std::abs(x)); };
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(base.dr1(i, k), fd1[i], tol(fd1[i])) << label << " dr1(" << i << "," << k << ")";
      EXPECT_NEAR(base.dr2(i, k), fd2[i], tol(fd2[i])) << label << " dr2(" << i << "," << k << ")";
    }
    EXPECT_NEAR(base.darc(0, k), fda, tol(fda)) << label << " darc(" << k << ")";
  }
}

// The gradient of the wrapped length |P1 - r1| + arc + |r2 - P2| with respect to the
// six inputs, from a solution's derivatives (the chain rule through r1, r2, arc).
inline Eigen::Matrix<double, 1, 6> wrapped_length_gradient(const wrap::WrapSolution& s,
                                                           const Eigen::Vector3d& p1,
                                                           const Eigen::Vector3d& p2) {
  const Eigen::Vector3d u1 = (p1 - s.r1).normalized(), u2 = (p2 - s.r2).normalized();
  Eigen::Matrix<double, 1, 6> g = s.darc;
  g -= u1.transpose() * s.dr1;
  g -= u2.transpose() * s.dr2;
  g.leftCols<3>() += u1.transpose();
  g.rightCols<3>() += u2.transpose();
  return g;
}

}  // namespace reconsim::test
