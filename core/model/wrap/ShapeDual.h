// Forward-mode dual numbers for the sphere, ellipsoid and torus: a value and its six
// partial derivatives with respect to (P1.x, P1.y, P1.z, P2.x, P2.y, P2.z), carried
// through each shape's construction so that its tangent points and arc come with
// exact derivatives. Branches look at values only. Internal to core/model/wrap.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace reconsim::wrap::shape {

using Grad = Eigen::Matrix<double, 6, 1>;

struct Dual {
  double v = 0.0;
  Grad d = Grad::Zero();

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: a constant converts implicitly
  Dual(double value, const Grad& grad) : v(value), d(grad) {}
  static Dual variable(double value, int index) {
    Dual x(value);
    x.d[index] = 1.0;
    return x;
  }

  Dual& operator+=(const Dual& o) { v += o.v; d += o.d; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; d -= o.d; return *this; }
  Dual& operator*=(const Dual& o) { d = d * o.v + o.d * v; v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) {
    const double inv = 1.0 / o.v;
    d = (d - o.d * (v * inv)) * inv;
    v *= inv;
    return *this;
  }
};

inline Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
inline Dual operator+(Dual a, const Dual& b) { return a += b; }
inline Dual operator-(Dual a, const Dual& b) { return a -= b; }
inline Dual operator*(Dual a, const Dual& b) { return a *= b; }
inline Dual operator/(Dual a, const Dual& b) { return a /= b; }
inline bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
inline bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }

inline Dual sqrt(const Dual& a) {
  const double s = std::sqrt(a.v);
  return {s, a.d * (s > 0.0 ? 0.5 / s : 0.0)};
}
inline Dual sin(const Dual& a) { return {std::sin(a.v), a.d * std::cos(a.v)}; }
inline Dual cos(const Dual& a) { return {std::cos(a.v), a.d * -std::sin(a.v)}; }
inline Dual atan2(const Dual& y, const Dual& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return {std::atan2(y.v, x.v), r2 > 0.0 ? Grad((y.d * x.v - x.d * y.v) / r2) : Grad::Zero()};
}
inline Dual abs(const Dual& a) { return a.v < 0.0 ? -a : a; }

inline double value(double a) { return a; }
inline double value(const Dual& a) { return a.v; }

// A 3-vector of any scalar (double or Dual), with the few operations the shapes use.
template <class T>
struct V3 {
  T x[3];
  V3() : x{T(0.0), T(0.0), T(0.0)} {}
  V3(T a, T b, T c) : x{a, b, c} {}
  template <class U>
  static V3 from(const Eigen::Matrix<U, 3, 1>& e) {
    return {T(e[0]), T(e[1]), T(e[2])};
  }
  T& operator[](int i) { return x[i]; }
  const T& operator[](int i) const { return x[i]; }
  V3 operator+(const V3& o) const { return {x[0] + o[0], x[1] + o[1], x[2] + o[2]}; }
  V3 operator-(const V3& o) const { return {x[0] - o[0], x[1] - o[1], x[2] - o[2]}; }
  V3 operator-() const { return {-x[0], -x[1], -x[2]}; }
  V3 operator*(const T& s) const { return {x[0] * s, x[1] * s, x[2] * s}; }
  V3 operator/(const T& s) const { return {x[0] / s, x[1] / s, x[2] / s}; }
};

template <class T>
T dot(const V3<T>& a, const V3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
T norm(const V3<T>& a) {
  using std::sqrt;
  return sqrt(dot(a, a));
}
// The unit vector along a, or zero for a zero vector (OpenSim's NormalizeOrZero).
template <class T>
V3<T> unit(const V3<T>& a) {
  const T n = norm(a);
  return value(n) > 0.0 ? a / n : V3<T>();
}
// The angle between two vectors, in [0, pi]: atan2 keeps the derivative finite
// where acos's would not be, and agrees with acos of the unit dot to the last bits.
template <class T>
T angle_between(const V3<T>& a, const V3<T>& b) {
  using std::atan2;
  return atan2(norm(cross(a, b)), dot(a, b));
}

template <class T>
Eigen::Vector3d value(const V3<T>& a) {
  return {value(a[0]), value(a[1]), value(a[2])};
}
// The 3x6 derivative of a dual vector.
inline Eigen::Matrix<double, 3, 6> jacobian(const V3<Dual>& a) {
  Eigen::Matrix<double, 3, 6> j;
  for (int i = 0; i < 3; ++i) j.row(i) = a[i].d.transpose();
  return j;
}
// The two end points as dual variables: P1 holds partials 0..2, P2 partials 3..5.
inline void seed(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, V3<Dual>& d1,
                 V3<Dual>& d2) {
  for (int i = 0; i < 3; ++i) {
    d1[i] = Dual::variable(p1[i], i);
    d2[i] = Dual::variable(p2[i], 3 + i);
  }
}

// DSIGN of OpenSim (and SIMM): zero counts as positive.
inline int sign_of(double a) { return a >= 0.0 ? 1 : -1; }

}  // namespace reconsim::wrap::shape
