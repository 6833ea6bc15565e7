#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "model/AllocationCounter.h"
#include "reconsim/model/ScalarFunction.h"

namespace reconsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The knee's anterior-posterior translation, function f1 of Delp (1990), Chapter 3.
const std::vector<double> kKneeX = {-120, -100, -80, -60, -40, -20, -10, 0};
const std::vector<double> kKneeY = {-0.003, 0.001, 0.004, 0.004, 0.002, -0.001, -0.003, -0.005};

// ---------------------------------------------------------------------------------------------
// An independent reference for FMM's spline: solve for the knot second derivatives M with a dense
// solver, writing the conditions the way a textbook states them rather than FMM's in-place code.
//   interior knots: h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (D[i] - D[i-1])
//   n >= 4 ends:    s''' on the end interval = 6 * third divided difference of the 4 end knots
//   n == 3:         s''' = 0 on both intervals (FMM's zero right-hand sides)
class ReferenceSpline {
 public:
  ReferenceSpline(std::vector<double> x, std::vector<double> y)
      : x_(std::move(x)), y_(std::move(y)) {
    const int n = static_cast<int>(x_.size());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    auto h = [&](int i) { return x_[i + 1] - x_[i]; };
    auto slope = [&](int i) { return (y_[i + 1] - y_[i]) / h(i); };
    for (int i = 1; i < n - 1; ++i) {
      a(i, i - 1) = h(i - 1);
      a(i, i) = 2 * (h(i - 1) + h(i));
      a(i, i + 1) = h(i);
      rhs(i) = 6 * (slope(i) - slope(i - 1));
    }
    // (M[1] - M[0]) / h[0] = s''' on the first interval; likewise at the last.
    a(0, 0) = -1 / h(0);
    a(0, 1) = 1 / h(0);
    a(n - 1, n - 2) = -1 / h(n - 2);
    a(n - 1, n - 1) = 1 / h(n - 2);
    if (n >= 4) {
      rhs(0) = 6 * divided_difference(0, 3);
      rhs(n - 1) = 6 * divided_difference(n - 4, n - 1);
    }
    m_ = a.fullPivLu().solve(rhs);
  }

  double value(double t) const {
    const int n = static_cast<int>(x_.size());
    if (t < x_[0]) return y_[0] + (t - x_[0]) * derivative(x_[0]);
    if (t > x_[n - 1]) return y_[n - 1] + (t - x_[n - 1]) * derivative(x_[n - 1]);
    const int i = interval(t);
    const double h = x_[i + 1] - x_[i], p = x_[i + 1] - t, q = t - x_[i];
    return m_(i) * p * p * p / (6 * h) + m_(i + 1) * q * q * q / (6 * h) +
           (y_[i] / h - m_(i) * h / 6) * p + (y_[i + 1] / h - m_(i + 1) * h / 6) * q;
  }

  double derivative(double t) const {
    const int n = static_cast<int>(x_.size());
    t = std::min(std::max(t, x_[0]), x_[n - 1]);
    const int i = interval(t);
    const double h = x_[i + 1] - x_[i], p = x_[i + 1] - t, q = t - x_[i];
    return -m_(i) * p * p / (2 * h) + m_(i + 1) * q * q / (2 * h) - (y_[i] / h - m_(i) * h / 6) +
           (y_[i + 1] / h - m_(i + 1) * h / 6);
  }

 private:
  double divided_difference(int first, int last) const {
    if (first == last) return y_[first];
    return (divided_difference(first + 1, last) - divided_difference(first, last - 1)) /
           (x_[last] - x_[first]);
  }
  int interval(double t) const {
    int i = 0;
    while (i + 2 < static_cast<int>(x_.size()) && t >= x_[i + 1]) ++i;
    return i;
  }

  std::vector<double> x_, y_;
  Eigen::VectorXd m_;
};

// Evenly spread sample points from lo to hi.
std::vector<double> samples(double lo, double hi, int count) {
  std::vector<double> t;
  for (int i = 0; i < count; ++i) t.push_back(lo + (hi - lo) * i / (count - 1));
  return t;
}

ScalarFunction knee_spline() {
  return ScalarFunction(FunctionKind::NaturalCubicSpline, kKneeX, kKneeY);
}

// ---------------------------------------------------------------------------------------------
// Spline

TEST(ScalarFunctionSpline, InterpolatesEveryKnotExactly) {
  const ScalarFunction f = knee_spline();
  for (std::size_t i = 0; i < kKneeX.size(); ++i) EXPECT_EQ(f.value(kKneeX[i]), kKneeY[i]) << i;
}

TEST(ScalarFunctionSpline, MatchesIndependentDenseSolveOnKneeFunction) {
  const ScalarFunction f = knee_spline();
  const ReferenceSpline reference(kKneeX, kKneeY);
  // A few values between knots, and a dense sweep including the extrapolated ends.
  for (double t : {-110.0, -95.0, -70.0, -50.0, -30.0, -15.0, -5.0, -1.0}) {
    EXPECT_NEAR(f.value(t), reference.value(t), 1e-12) << t;
    EXPECT_NEAR(f.derivative(t), reference.derivative(t), 1e-12) << t;
  }
  for (double t : samples(-140, 20, 641)) {
    EXPECT_NEAR(f.value(t), reference.value(t), 1e-12) << t;
    EXPECT_NEAR(f.derivative(t), reference.derivative(t), 1e-12) << t;
  }
}

TEST(ScalarFunctionSpline, KneeFunctionHandCheckedShape) {
  // The data rise from -0.003 to a plateau near 0.004 and fall to -0.005: the spline must stay
  // near the data, e.g. between the two 0.004 knots it bulges slightly above 0.004.
  const ScalarFunction f = knee_spline();
  EXPECT_GT(f.value(-70), 0.004);
  EXPECT_LT(f.value(-70), 0.0045);
  EXPECT_GT(f.derivative(-110), 0.0);
  EXPECT_LT(f.derivative(-5), 0.0);
}

TEST(ScalarFunctionSpline, ReproducesCubicPolynomialExactly) {
  auto cubic = [](double t) { return 0.3 * t * t * t - 1.2 * t * t + 0.5 * t - 2.0; };
  auto cubic_slope = [](double t) { return 0.9 * t * t - 2.4 * t + 0.5; };
  const std::vector<std::vector<double>> knot_sets = {{-2.0, -1.3, 0.1, 1.7, 3.0},
                                                      {-2.0, -1.7, -0.4, 0.0, 0.9, 2.2},
                                                      {-2.0, -1.1, -0.95, 0.3, 0.35, 1.4, 3.0},
                                                      {-1.5, -1.0, -0.2, 0.4, 1.1, 1.3, 2.6, 3.0}};
  for (const auto& x : knot_sets) {
    std::vector<double> y;
    for (double t : x) y.push_back(cubic(t));
    const ScalarFunction f(FunctionKind::NaturalCubicSpline, x, y);
    for (double t : samples(x.front(), x.back(), 301)) {
      EXPECT_NEAR(f.value(t), cubic(t), 1e-12) << "n=" << x.size() << " t=" << t;
      EXPECT_NEAR(f.derivative(t), cubic_slope(t), 1e-12) << "n=" << x.size() << " t=" << t;
    }
  }
}

TEST(ScalarFunctionSpline, DerivativeMatchesCentralDifference) {
  const ScalarFunction f = knee_spline();
  const double h = 1e-4;
  // Avoid straddling a knot (the second derivative jumps at the end knots) by staying off them.
  for (double t : samples(-150.3, 30.3, 400)) {
    const double central = (f.value(t + h) - f.value(t - h)) / (2 * h);
    EXPECT_NEAR(f.derivative(t), central, 1e-9) << t;
  }
}

TEST(ScalarFunctionSpline, ContinuousValueSlopeAndCurvatureAtInteriorKnots) {
  const ScalarFunction f = knee_spline();
  for (std::size_t k = 1; k + 1 < kKneeX.size(); ++k) {
    const double xk = kKneeX[k];
    // Value: the left piece's limit.
    EXPECT_NEAR(f.value(std::nextafter(xk, -kInf)), f.value(xk), 1e-15) << xk;
    // Slope: one-sided 4-point differences are exact for a cubic piece.
    const double h = 0.5;
    const double left_slope = (11 * f.value(xk) - 18 * f.value(xk - h) + 9 * f.value(xk - 2 * h) -
                               2 * f.value(xk - 3 * h)) /
                              (6 * h);
    EXPECT_NEAR(left_slope, f.derivative(xk), 1e-12) << xk;
    // Curvature: one-sided 3-point differences of the (quadratic) slope are exact.
    const double left_curvature = (3 * f.derivative(std::nextafter(xk, -kInf)) -
                                   4 * f.derivative(xk - h) + f.derivative(xk - 2 * h)) /
                                  (2 * h);
    const double right_curvature =
        (-3 * f.derivative(xk) + 4 * f.derivative(xk + h) - f.derivative(xk + 2 * h)) / (2 * h);
    EXPECT_NEAR(left_curvature, right_curvature, 1e-12) << xk;
  }
}

TEST(ScalarFunctionSpline, ExtrapolatesLinearlyWithEndSlopes) {
  const ScalarFunction f = knee_spline();
  const double left_slope = f.derivative(kKneeX.front());
  const double right_slope = f.derivative(kKneeX.back());
  for (double dx : {0.5, 10.0, 100.0}) {
    EXPECT_NEAR(f.value(kKneeX.front() - dx), kKneeY.front() - dx * left_slope, 1e-15);
    EXPECT_NEAR(f.value(kKneeX.back() + dx), kKneeY.back() + dx * right_slope, 1e-15);
    EXPECT_EQ(f.derivative(kKneeX.front() - dx), left_slope);
    EXPECT_EQ(f.derivative(kKneeX.back() + dx), right_slope);
  }
  // The end slopes are the spline's own slopes at the end knots (continuous first derivative).
  const double h = 1e-6;
  EXPECT_NEAR(left_slope, (f.value(kKneeX.front() + h) - kKneeY.front()) / h, 1e-8);
  EXPECT_NEAR(right_slope, (kKneeY.back() - f.value(kKneeX.back() - h)) / h, 1e-8);
}

TEST(ScalarFunctionSpline, TwoPointsIsAStraightLine) {
  const ScalarFunction f(FunctionKind::NaturalCubicSpline, {1.0, 3.0}, {2.0, 6.0});
  for (double t : samples(-5, 9, 57)) {
    EXPECT_NEAR(f.value(t), 2.0 * t, 1e-14) << t;
    EXPECT_EQ(f.derivative(t), 2.0) << t;
  }
}

TEST(ScalarFunctionSpline, ThreePointsIsTheParabolaThroughThem) {
  // FMM's zero end right-hand sides for n == 3 force a zero third derivative.
  auto parabola = [](double t) { return 2.0 * t * t - 3.0 * t + 1.0; };
  const std::vector<double> x = {-1.0, 0.5, 2.0};
  const ScalarFunction f(FunctionKind::NaturalCubicSpline, x,
                         {parabola(x[0]), parabola(x[1]), parabola(x[2])});
  for (double t : samples(-1, 2, 61)) {
    EXPECT_NEAR(f.value(t), parabola(t), 1e-13) << t;
    EXPECT_NEAR(f.derivative(t), 4.0 * t - 3.0, 1e-13) << t;
  }
  const ReferenceSpline reference(x, {parabola(x[0]), parabola(x[1]), parabola(x[2])});
  for (double t : samples(-3, 4, 71)) EXPECT_NEAR(f.value(t), reference.value(t), 1e-12) << t;
}

TEST(ScalarFunctionSpline, FourPointsMatchesReference) {
  const std::vector<double> x = {0.0, 0.3, 1.9, 2.0};
  const std::vector<double> y = {1.0, -2.0, 0.5, 0.25};
  const ScalarFunction f(FunctionKind::NaturalCubicSpline, x, y);
  const ReferenceSpline reference(x, y);
  for (double t : samples(-1, 3, 81)) {
    EXPECT_NEAR(f.value(t), reference.value(t), 1e-12) << t;
    EXPECT_NEAR(f.derivative(t), reference.derivative(t), 1e-12) << t;
  }
}

TEST(ScalarFunctionSpline, ValueDoesNotAllocate) {
  const ScalarFunction f = knee_spline();
  const std::vector<double> t = samples(-150, 30, 1000);
  double sum = 0.0;
  EXPECT_EQ(test::allocations_during([&] {
              for (double v : t) sum += f.value(v) + f.derivative(v);
            }),
            0);
  EXPECT_TRUE(std::isfinite(sum));

  // The counter does see allocations (so the zero above means something).
  std::vector<double>* allocated = nullptr;
  EXPECT_GE(test::allocations_during([&] { allocated = new std::vector<double>(t); }), 2);
  delete allocated;
}

TEST(ScalarFunctionSpline, NonFiniteArgument) {
  const ScalarFunction f = knee_spline();
  EXPECT_TRUE(std::isnan(f.value(kNaN)));
  EXPECT_TRUE(std::isinf(f.value(kInf)));
  EXPECT_TRUE(std::isinf(f.value(-kInf)));
  EXPECT_TRUE(std::isnan(f.derivative(kNaN)));
}

// ---------------------------------------------------------------------------------------------
// Linear and Step

TEST(ScalarFunctionLinear, InterpolatesAndExtrapolatesWithEndSegments) {
  const ScalarFunction f(FunctionKind::Linear, {0.0, 1.0, 3.0}, {0.0, 2.0, 1.0});
  EXPECT_EQ(f.value(0.0), 0.0);
  EXPECT_EQ(f.value(1.0), 2.0);
  EXPECT_EQ(f.value(3.0), 1.0);
  EXPECT_DOUBLE_EQ(f.value(0.5), 1.0);
  EXPECT_DOUBLE_EQ(f.value(2.0), 1.5);
  EXPECT_DOUBLE_EQ(f.value(-1.0), -2.0);  // slope 2
  EXPECT_DOUBLE_EQ(f.value(5.0), 0.0);    // slope -0.5
  EXPECT_EQ(f.derivative(-1.0), 2.0);
  EXPECT_EQ(f.derivative(0.5), 2.0);
  EXPECT_EQ(f.derivative(1.0), -0.5);  // a knot takes the slope of the segment it starts
  EXPECT_EQ(f.derivative(2.0), -0.5);
  EXPECT_EQ(f.derivative(9.0), -0.5);
}

TEST(ScalarFunctionStep, HoldsValueUntilNextKnot) {
  const ScalarFunction f(FunctionKind::Step, {0.0, 1.0, 3.0}, {5.0, 7.0, -1.0});
  EXPECT_EQ(f.value(-10.0), 5.0);
  EXPECT_EQ(f.value(0.0), 5.0);
  EXPECT_EQ(f.value(0.999), 5.0);
  EXPECT_EQ(f.value(1.0), 7.0);
  EXPECT_EQ(f.value(2.999), 7.0);
  EXPECT_EQ(f.value(3.0), -1.0);
  EXPECT_EQ(f.value(1e9), -1.0);
  EXPECT_EQ(f.value(kInf), -1.0);
  EXPECT_EQ(f.value(-kInf), 5.0);
  for (double t : {-10.0, 0.0, 0.5, 1.0, 3.0, 10.0}) EXPECT_EQ(f.derivative(t), 0.0);
}

TEST(ScalarFunctionKind, NamesAndDefault) {
  EXPECT_STREQ(to_string(FunctionKind::NaturalCubicSpline), "natural_cubic_spline");
  EXPECT_STREQ(to_string(FunctionKind::Linear), "linear");
  EXPECT_STREQ(to_string(FunctionKind::Step), "step");
  const ScalarFunction zero;
  EXPECT_EQ(zero.kind(), FunctionKind::Linear);
  EXPECT_EQ(zero.size(), 2u);
  EXPECT_EQ(zero.value(-3.0), 0.0);
  EXPECT_EQ(zero.value(0.4), 0.0);
  EXPECT_EQ(zero.derivative(7.0), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Validation

TEST(ScalarFunctionProblems, ReportsFirstBadPoint) {
  using F = ScalarFunction;
  EXPECT_FALSE(F::find_problem(kKneeX, kKneeY).has_value());

  auto problem = F::find_problem({0.0}, {1.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first, 0u);
  EXPECT_NE(problem->second.find("at least 2 points are needed"), std::string::npos);

  problem = F::find_problem({}, {});
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->second.find("at least 2 points"), std::string::npos);

  problem = F::find_problem({0.0, 1.0, 2.0}, {0.0, 1.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first, 2u);
  EXPECT_NE(problem->second.find("x and y differ in length"), std::string::npos);

  problem = F::find_problem({0.0, 1.0, 2.0, 1.5}, {0.0, 0.0, 0.0, 0.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first, 3u);
  EXPECT_EQ(problem->second, "x values must increase strictly (x[3]=1.5 after x[2]=2)");

  problem = F::find_problem({0.0, 1.0, 1.0}, {0.0, 0.0, 0.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first, 2u);
  EXPECT_NE(problem->second.find("increase strictly"), std::string::npos);

  problem = F::find_problem({0.0, kNaN, 2.0}, {0.0, 0.0, 0.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first, 1u);
  EXPECT_EQ(problem->second, "x[1] is not a finite number");

  problem = F::find_problem({0.0, 1.0, 2.0}, {0.0, 0.0, kInf});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first, 2u);
  EXPECT_EQ(problem->second, "y[2] is not a finite number");

  // Finite but overflowing: the spacing, or the slope.
  problem = F::find_problem({-1e308, 1e308}, {0.0, 0.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first, 1u);
  problem = F::find_problem({0.0, 1e-310}, {0.0, 1.0});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first, 1u);
  problem = F::find_problem({0.0, 1.0, 2.0, 3.0}, {1e308, -1e308, 1e308, -1e308});
  ASSERT_TRUE(problem);
}

TEST(ScalarFunctionProblems, ConstructorThrowsWithMessage) {
  try {
    ScalarFunction(FunctionKind::NaturalCubicSpline, {0.0, 2.0, 1.0}, {0.0, 0.0, 0.0});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "x values must increase strictly (x[2]=1 after x[1]=2)");
  }
  EXPECT_THROW(ScalarFunction(FunctionKind::Step, {0.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(ScalarFunction(FunctionKind::Linear, {0.0, 1.0}, {0.0}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Scaling and editing

TEST(ScalarFunctionScale, EqualsOriginalAtScaledArgument) {
  const double degrees_to_radians = std::acos(-1.0) / 180.0;
  for (FunctionKind kind :
       {FunctionKind::NaturalCubicSpline, FunctionKind::Linear, FunctionKind::Step}) {
    const ScalarFunction original(kind, kKneeX, kKneeY);
    ScalarFunction scaled = original;
    scaled.scale(degrees_to_radians, 1000.0);  // degrees -> radians, m -> mm
    // 236 samples: the spacing (180/235 degrees) puts no sample on a knot, where Step could
    // round to either side.
    for (double t : samples(-150 * degrees_to_radians, 30 * degrees_to_radians, 236)) {
      const double expected = original.value(t / degrees_to_radians) * 1000.0;
      EXPECT_NEAR(scaled.value(t), expected, 1e-12) << to_string(kind) << " " << t;
    }
  }
  ScalarFunction f = knee_spline();
  EXPECT_THROW(f.scale(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(f.scale(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(f.scale(kNaN, 1.0), std::invalid_argument);
  EXPECT_THROW(f.scale(1.0, kInf), std::invalid_argument);
  EXPECT_THROW(f.scale(1e307, 1.0), std::invalid_argument);  // knots overflow
  EXPECT_EQ(f, knee_spline());                               // failed scaling changed nothing
}

TEST(ScalarFunctionEdit, SetPointRefits) {
  ScalarFunction f = knee_spline();
  f.set_point(3, -60.0, 0.006);
  EXPECT_EQ(f.value(-60.0), 0.006);
  std::vector<double> y = kKneeY;
  y[3] = 0.006;
  EXPECT_EQ(f, ScalarFunction(FunctionKind::NaturalCubicSpline, kKneeX, y));
  const ReferenceSpline reference(kKneeX, y);
  for (double t : samples(-130, 10, 29)) EXPECT_NEAR(f.value(t), reference.value(t), 1e-12);

  EXPECT_THROW(f.set_point(3, -30.0, 0.0), std::invalid_argument);  // would break the x order
  EXPECT_THROW(f.set_point(8, 1.0, 0.0), std::out_of_range);
  EXPECT_THROW(f.set_point(0, kNaN, 0.0), std::invalid_argument);
  EXPECT_EQ(f, ScalarFunction(FunctionKind::NaturalCubicSpline, kKneeX, y));
}

TEST(ScalarFunctionEdit, InsertPointKeepsOrder) {
  ScalarFunction f = knee_spline();
  f.insert_point(-90.0, 0.003);
  f.insert_point(-130.0, -0.004);
  f.insert_point(5.0, -0.006);
  ASSERT_EQ(f.size(), kKneeX.size() + 3);
  EXPECT_EQ(f.x().front(), -130.0);
  EXPECT_EQ(f.x()[2], -100.0);
  EXPECT_EQ(f.x()[3], -90.0);
  EXPECT_EQ(f.x().back(), 5.0);
  EXPECT_EQ(f.value(-90.0), 0.003);
  EXPECT_EQ(f.value(5.0), -0.006);
  EXPECT_THROW(f.insert_point(-90.0, 1.0), std::invalid_argument);  // duplicate x
  EXPECT_THROW(f.insert_point(1.0, kNaN), std::invalid_argument);
  EXPECT_EQ(f.size(), kKneeX.size() + 3);
}

TEST(ScalarFunctionEdit, RemovePoint) {
  ScalarFunction f = knee_spline();
  f.remove_point(0);
  f.remove_point(f.size() - 1);
  EXPECT_EQ(f, ScalarFunction(FunctionKind::NaturalCubicSpline,
                              std::vector<double>(kKneeX.begin() + 1, kKneeX.end() - 1),
                              std::vector<double>(kKneeY.begin() + 1, kKneeY.end() - 1)));
  EXPECT_THROW(f.remove_point(99), std::out_of_range);
  while (f.size() > 2) f.remove_point(1);
  EXPECT_THROW(f.remove_point(0), std::invalid_argument);
  EXPECT_EQ(f.size(), 2u);
  // Down to the straight line through the remaining knots (-100, 0.001) and (-10, -0.003).
  EXPECT_EQ(f.x(), (std::vector<double>{-100.0, -10.0}));
  EXPECT_NEAR(f.value(-55.0), (0.001 + -0.003) / 2, 1e-15);
}

TEST(ScalarFunctionEdit, SetPointsCanChangeSizeAndEqualityUsesKind) {
  ScalarFunction f = knee_spline();
  f.set_points({0.0, 1.0}, {0.0, 1.0});
  EXPECT_EQ(f.size(), 2u);
  EXPECT_EQ(f.value(0.25), 0.25);
  EXPECT_NE(f, ScalarFunction(FunctionKind::Linear, {0.0, 1.0}, {0.0, 1.0}));
  EXPECT_EQ(f, ScalarFunction(FunctionKind::NaturalCubicSpline, {0.0, 1.0}, {0.0, 1.0}));
  EXPECT_THROW(f.set_points({0.0, 1.0}, {0.0}), std::invalid_argument);
  EXPECT_EQ(f.size(), 2u);
}


TEST(ScalarFunctionValueAndDerivative, EqualsValueAndDerivativeEverywhere) {
  for (FunctionKind kind : {FunctionKind::NaturalCubicSpline, FunctionKind::Linear,
                            FunctionKind::Step}) {
    const ScalarFunction f(kind, {-2.0, -1.0, 0.5, 1.0, 3.0}, {1.0, -0.5, 0.25, 2.0, 1.5});
    for (double x = -4.0; x <= 5.0; x += 0.0625) {
      double slope = -1.0;
      const double value = f.value_and_derivative(x, slope);
      EXPECT_EQ(value, f.value(x)) << to_string(kind) << " x=" << x;
      EXPECT_EQ(slope, f.derivative(x)) << to_string(kind) << " x=" << x;
    }
  }
}

}  // namespace
}  // namespace reconsim
