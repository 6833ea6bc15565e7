// A segment over an ellipsoid, as OpenSim's WrapEllipsoid::wrapLine does it. The
// path is not a geodesic: it lies in the plane through P1, P2 and a point c1 on the
// surface chosen by one of three heuristics (hybrid, midpoint, axial), its tangent
// points are where lines from P1 and P2 in that plane touch the section, and its arc
// is OpenSim's sum of chords of about 1 mm along that section.
//
// Where ReconSim computes the same thing differently:
//  * the tangent points are exact (the polar line of P in the plane meets the
//    section), where OpenSim's Levenberg-Marquardt stops at a residual of 1e-8;
//  * the closest-point Newton iterations run to machine precision, where OpenSim's
//    stop at |f| < 1e-9, so that the result is a smooth function of P1 and P2 and its
//    derivatives (carried by dual numbers) are those of the length;
// both change the total length by far less than 1e-7 m.
#include <algorithm>
#include <cmath>
#include <limits>

#include "reconsim/model/wrap/ShapeArcs.h"
#include "reconsim/model/wrap/ShapeDual.h"
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

using shape::Dual;
using shape::sign_of;
using shape::V3;
using shape::value;

namespace {

constexpr double kPi = 3.14159265358979323846;
// OpenSim's constants: the blend between Frans' axis-plane point and the fan
// (MU_BLEND_MIN must exceed cos 45 degrees), the fade near the chord's ends, the
// fan's samples, and the chords of the arc.
constexpr double kMuBlendMin = 0.7073;
constexpr double kMuBlendMax = 0.9;
constexpr double kSvBoundaryBlend = 0.3;
constexpr int kFanSamples = 300;
constexpr double kChord = 0.001;  // metres
constexpr int kMaxChords = 499;
// SIMM's roundoff: a coordinate this near 0 puts a point "on" a coordinate plane.
constexpr double kRoundoff = 2e-13;

// Newton on Eberly's function of t, in doubles to machine precision (from his start),
// then once more on the scalar type: at the root that last step changes the value by
// rounding only, and gives the derivative -f_x/f_t of the root exactly.
template <class T, class F>
T newton_root(double t, F&& f_and_slope) {
  for (int i = 0; i < 100; ++i) {
    double f, fp;
    f_and_slope(t, f, fp);
    if (f == 0.0 || fp == 0.0) break;
    const double step = f / fp;
    t -= step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(t))) break;
  }
  return T(t);
}

// The point of the ellipse (x/a)^2 + (y/b)^2 = 1 nearest (u, v) (Eberly, Graphics
// Gems IV, with its special cases near the axes, as OpenSim has them).
template <class T>
void closest_on_ellipse(double a, double b, const T& u, const T& v, T& x, T& y) {
  using std::abs;
  using std::sqrt;
  const double a2 = a * a, b2 = b * b;
  const bool near_x = std::abs(value(u)) <= kRoundoff;
  const bool near_y = std::abs(value(v)) <= kRoundoff;
  if (near_x && near_y) {
    if (a < b) {
      x = T(value(u) < 0.0 ? -a : a), y = v;
    } else {
      x = u, y = T(value(v) < 0.0 ? -b : b);
    }
    return;
  }
  if (near_x) {
    if (a >= b || std::abs(value(v)) >= b - a2 / b) {
      x = u, y = T(value(v) >= 0.0 ? b : -b);
    } else {
      y = v * (b2 / (b2 - a2));
      const T ydb = y / b;
      x = sqrt(abs(T(1.0) - ydb * ydb)) * a;
    }
    return;
  }
  if (near_y) {
    if (b >= a || std::abs(value(u)) >= a - b2 / a) {
      x = T(value(u) >= 0.0 ? a : -a), y = v;
    } else {
      x = u * (a2 / (a2 - b2));
      const T xda = x / a;
      y = sqrt(abs(T(1.0) - xda * xda)) * b;
    }
    return;
  }
  const double uv = value(u), vv = value(v);
  const double start = (uv / a) * (uv / a) + (vv / b) * (vv / b) < 1.0
                           ? 0.0
                           : std::max(a, b) * std::sqrt(uv * uv + vv * vv);
  auto fun = [&](const auto& t, const auto& uu, const auto& vv2, auto& f, auto& fp) {
    const auto p = t + a2, q = t + b2;
    const auto a2u2 = uu * uu * a2, b2v2 = vv2 * vv2 * b2;
    f = p * p * q * q - a2u2 * q * q - b2v2 * p * p;
    fp = (p * q * (p + q) - a2u2 * q - b2v2 * p) * 2.0;
  };
  const T t0 = newton_root<T>(start, [&](double t, double& f, double& fp) {
    fun(t, uv, vv, f, fp);
  });
  T f, fp;
  fun(t0, u, v, f, fp);
  const T t = t0 - f / fp;
  x = u * a2 / (t + a2);
  y = v * b2 / (t + b2);
}

// The axes of the ellipsoid in the normalised units (`a`) and in metres (`dims`: its
// choice of section when a point lies on two coordinate planes reads these).
struct Axes {
  double a[3];
  double dims[3];
};

// The point of the ellipsoid nearest p (Eberly's 3D Newton), or, with
// `section` = 0, 1 or 2 (or p on that coordinate plane), the nearest point of the
// ellipse cut by that plane, with p's coordinate there kept.
template <class T>
V3<T> closest_on_ellipsoid(const Axes& ax, const V3<T>& p, int section = -1) {
  if (section < 0) {
    double least = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (std::abs(value(p[i])) <= kRoundoff) {
        double sum = 0.0;
        for (int j = 0; j < 3; ++j)
          if (j != i) sum += ax.dims[j];
        if (least > sum) section = i, least = sum;
      }
    }
  }
  const double* a = ax.a;
  V3<T> c = p;
  if (section == 0) {
    closest_on_ellipse(a[1], a[2], p[1], p[2], c[1], c[2]);
    return c;
  }
  if (section == 1) {
    closest_on_ellipse(a[2], a[0], p[2], p[0], c[2], c[0]);
    return c;
  }
  if (section == 2) {
    closest_on_ellipse(a[0], a[1], p[0], p[1], c[0], c[1]);
    return c;
  }
  const double a2 = a[0] * a[0], b2 = a[1] * a[1], c2 = a[2] * a[2];
  const Eigen::Vector3d pv = value(p);
  const double inside = (pv[0] / a[0]) * (pv[0] / a[0]) + (pv[1] / a[1]) * (pv[1] / a[1]) +
                        (pv[2] / a[2]) * (pv[2] / a[2]);
  const double start = inside < 1.0 ? 0.0 : std::max({a[0], a[1], a[2]}) * pv.norm();
  auto fun = [&](const auto& t, const auto& u, const auto& v, const auto& w, auto& f, auto& fp) {
    const auto P = t + a2, Q = t + b2, R = t + c2;
    const auto a2u2 = u * u * a2, b2v2 = v * v * b2, c2w2 = w * w * c2;
    f = P * P * Q * Q * R * R - a2u2 * Q * Q * R * R - b2v2 * P * P * R * R -
        c2w2 * P * P * Q * Q;
    fp = (P * Q * R * (Q * R + P * R + P * Q) - a2u2 * Q * R * (Q + R) -
          b2v2 * P * R * (P + R) - c2w2 * P * Q * (P + Q)) *
         2.0;
  };
  const T t0 = newton_root<T>(start, [&](double t, double& f, double& fp) {
    fun(t, pv[0], pv[1], pv[2], f, fp);
  });
  T f, fp;
  fun(t0, p[0], p[1], p[2], f, fp);
  const T t = t0 - f / fp;
  return {p[0] * a2 / (t + a2), p[1] * b2 / (t + b2), p[2] * c2 / (t + c2)};
}

template <class T>
T ellipsoid_level(const double* a, const V3<T>& p) {  // sum (p_i/a_i)^2 - 1
  T e(-1.0);
  for (int i = 0; i < 3; ++i) e += (p[i] / a[i]) * (p[i] / a[i]);
  return e;
}

// The point where the line from p in the plane (n . x + n4 = 0, which holds p)
// touches the section, nearer `start`. Tangency, (A r) . (p - r) = 0 with r on the
// ellipsoid, is the linear condition (A p) . r = 1 (the polar plane of p): so r is
// on the line where the two planes meet, at one of its two crossings.
template <class T>
V3<T> tangent_point(const double* a, const V3<T>& p, const V3<T>& n, const T& n4,
                    const V3<T>& start) {
  using std::sqrt;
  V3<T> g;
  for (int i = 0; i < 3; ++i) g[i] = p[i] / (a[i] * a[i]);
  const V3<T> w = cross(n, g);
  const T nn = dot(n, n), ng = dot(n, g), gg = dot(g, g);
  const T det = nn * gg - ng * ng;
  const T alpha = (-n4 * gg - ng) / det;
  const T beta = (nn - ng * -n4) / det;
  const V3<T> x0 = n * alpha + g * beta;
  T qa(0.0), qb(0.0), qc(-1.0);
  for (int i = 0; i < 3; ++i) {
    const double inv = 1.0 / (a[i] * a[i]);
    qa += w[i] * w[i] * inv;
    qb += x0[i] * w[i] * (2.0 * inv);
    qc += x0[i] * x0[i] * inv;
  }
  T disc = qb * qb - qa * qc * 4.0;
  if (value(disc) < 0.0) disc = T(0.0);
  const T root = sqrt(disc);
  const V3<T> ra = x0 + w * ((-qb + root) / (qa * 2.0));
  const V3<T> rb = x0 + w * ((-qb - root) / (qa * 2.0));
  return (value(ra) - value(start)).norm() <= (value(rb) - value(start)).norm() ? ra : rb;
}

// OpenSim's arc: the section swept from r1 to r2 (the long way round if far) by
// rays from a0, where the plane meets the coordinate axis most normal to it.
template <class T>
struct Sweep {
  V3<T> a0, u1, across;
  T turn;  // signed angle from r1 to r2
};

template <class T>
Sweep<T> sweep_of(const V3<T>& r1, const V3<T>& r2, const V3<T>& n, const T& n4, bool far) {
  int j = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(value(n[i])) > std::abs(value(n[j]))) j = i;
  Sweep<T> s;
  s.a0[j] = -n4 / n[j];
  s.u1 = shape::unit(r1 - s.a0);
  const V3<T> u2 = shape::unit(r2 - s.a0);
  const T phi0 = shape::angle_between(s.u1, u2);
  const V3<T> normal = shape::unit(cross(s.u1, u2));
  s.across = cross(normal, s.u1);
  s.turn = far ? -(T(2.0 * kPi) - phi0) : phi0;
  return s;
}

// Where the ray from a0 at angle phi from u1 leaves the ellipsoid.
template <class T>
V3<T> sweep_point(const double* a, const Sweep<T>& s, const T& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const V3<T> dir = s.u1 * cos(phi) + s.across * sin(phi);
  T qa(0.0), qb(0.0), qc(-1.0);
  for (int i = 0; i < 3; ++i) {
    const double inv = 1.0 / (a[i] * a[i]);
    qa += dir[i] * dir[i] * inv;
    qb += dir[i] * s.a0[i] * (2.0 * inv);
    qc += s.a0[i] * s.a0[i] * inv;
  }
  const T mu = (-qb + sqrt(qb * qb - qa * qc * 4.0)) / (qa * 2.0);
  return s.a0 + dir * mu;
}

template <class T>
struct EllipsoidWrap {
  WrapCode code = WrapCode::NoWrap;
  V3<T> r1, r2;  // normalised units
  V3<T> n;       // the wrapping plane n . x + n4 = 0
  T n4;
  T arc;  // normalised units
  int pieces = 0;
  bool far = false;
};

// The chord sum from r1 to r2 and, for the wrong-way test, the first and last
// interior points. Returns the number of chords (1 when r1 and r2 are closer than a
// chord, and the arc is their distance).
template <class T>
int chord_sum(const double* a, double factor, EllipsoidWrap<T>& w, V3<T>* first, V3<T>* last) {
  const T len = shape::norm(w.r1 - w.r2);
  if (value(len) / factor < kChord) {
    w.arc = len;
    return 1;
  }
  const int n = std::min(static_cast<int>(value(len) / factor / kChord), kMaxChords);
  const Sweep<T> s = sweep_of(w.r1, w.r2, w.n, w.n4, w.far);
  const T step = s.turn / double(n);
  V3<T> previous = w.r1;
  T sum(0.0);
  for (int i = 1; i < n; ++i) {
    const V3<T> q = sweep_point(a, s, step * double(i));
    if (i == 1) *first = q;
    if (i == n - 1) *last = q;
    sum += shape::norm(q - previous);
    previous = q;
  }
  sum += shape::norm(w.r2 - previous);
  w.arc = sum;
  return n;
}

template <class T>
EllipsoidWrap<T> construct(const WrapObject& object, WrapMethod method, const V3<T>& p1m,
                           const V3<T>& p2m) {
  using std::abs;
  using std::sqrt;
  EllipsoidWrap<T> w;
  const Eigen::Vector3d& dims = object.dimensions;
  const double factor = 3.0 / (dims[0] + dims[1] + dims[2]);
  Axes ax;
  for (int i = 0; i < 3; ++i) ax.a[i] = dims[i] * factor, ax.dims[i] = dims[i];
  const double* a = ax.a;
  const V3<T> p1 = p1m * T(factor), p2 = p2m * T(factor);

  const T e1 = ellipsoid_level(a, p1), e2 = ellipsoid_level(a, p2);
  if (value(e1) < -1e-4 || value(e2) < -1e-4) {
    w.code = WrapCode::Inside;
    return w;
  }
  // P1 and P2 in (nearly) one direction from the centre.
  const Eigen::Vector3d u1v = value(p1).normalized(), u2v = value(p2).normalized();
  if (std::abs(u1v.dot(u2v) - 1.0) < 1e-4) return w;

  const V3<T> p12 = p1 - p2;
  T qa(0.0), qb(0.0), qc(-1.0);
  for (int i = 0; i < 3; ++i) {
    const double inv = 1.0 / (a[i] * a[i]);
    qa += p12[i] * p12[i] * inv;
    qb += p12[i] * p2[i] * (2.0 * inv);
    qc += p2[i] * p2[i] * inv;
  }
  const T disc = qb * qb - qa * qc * 4.0;
  if (value(disc) < 0.0) return w;
  const T l1 = (-qb + sqrt(disc)) / (qa * 2.0), l2 = (-qb - sqrt(disc)) / (qa * 2.0);
  if (!(0.0 < value(l1) && value(l1) < 1.0) || !(0.0 < value(l2) && value(l2) < 1.0)) return w;
  // Where the segment enters (near P1) and leaves the ellipsoid.
  const V3<T> x1 = p2 + p12 * l1, x2 = p2 + p12 * l2;
  const V3<T> chord = x2 - x1;

  // Frans' point: where the chord crosses the coordinate plane most normal to it,
  // moved to the nearest point of that plane's ellipse.
  const V3<T> dir = shape::unit(p12);
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(value(dir[i])) > std::abs(value(dir[best]))) best = i;
  T mu = abs(dir[best]);
  const T t_best = -x1[best] / chord[best];
  const V3<T> sv_best = x1 + chord * t_best;
  const V3<T> c1_best = closest_on_ellipsoid(ax, sv_best, best);

  V3<T> c1;
  bool fan_weighted = false;
  T fan_weight(0.0);  // depends on P1 and P2 through the blend
  if (method == WrapMethod::Midpoint) {
    c1 = closest_on_ellipsoid(ax, (x1 + x2) * T(0.5));
  } else {
    if (method == WrapMethod::Hybrid && value(mu) > kMuBlendMin) {
      // Fade Frans' point out where it falls near or beyond the chord's ends.
      const double tb = value(t_best);
      T s(1.0);
      if (tb < 0.0 || tb > 1.0) {
        s = T(0.0);
      } else if (tb < kSvBoundaryBlend) {
        s = t_best / kSvBoundaryBlend;
      } else if (tb > 1.0 - kSvBoundaryBlend) {
        s = (T(1.0) - t_best) / kSvBoundaryBlend;
      }
      if (value(s) < 1.0) mu = T(kMuBlendMin) + s * (mu - kMuBlendMin);
    }
    if (method == WrapMethod::Axial || value(mu) > kMuBlendMin) c1 = c1_best;
    if (method == WrapMethod::Hybrid && value(mu) < kMuBlendMax) {
      // The fan: the mean direction from points along the chord to their nearest
      // surface points, taken from the chord's middle.
      V3<T> sum;
      for (int i = 1; i < kFanSamples - 1; ++i) {
        const V3<T> sv = x1 + chord * T(double(i) / kFanSamples);
        sum = sum + shape::unit(closest_on_ellipsoid(ax, sv) - sv);
      }
      const V3<T> middle = x1 + chord * T(0.5);
      const V3<T> fan_point = closest_on_ellipsoid(ax, middle + shape::unit(sum));
      fan_weighted = true;
      if (value(mu) <= kMuBlendMin) {
        c1 = fan_point;
        fan_weight = T(1.0);
      } else {
        const T blend = (mu - kMuBlendMin) / (kMuBlendMax - kMuBlendMin);
        c1 = closest_on_ellipsoid(ax, c1 * blend + fan_point * (T(1.0) - blend));
        fan_weight = T(1.0) - blend;
      }
    }
  }

  // The tangent points are searched from c1, or, for axial with Frans' point off
  // the chord, from the crossings.
  V3<T> start1 = c1, start2 = c1;
  if (method == WrapMethod::Axial && !(value(t_best) > 0.0 && value(t_best) < 1.0)) {
    start1 = x1, start2 = x2;
  }
  const WrapQuadrant& q = object.quadrant;
  if (q.constrained() && sign_of(value(c1[q.axis])) != q.sign) {
    // c1 mirrored to the allowed side, then drawn towards the dividing plane by the
    // fan's weight. (OpenSim means to give a weight also where the fan was not
    // used, but its test for "not set" compares -infinity with itself within a
    // tolerance, which is never true: there is no blend then, as here.)
    c1[q.axis] = -c1[q.axis];
    start1 = start2 = c1;
    if (fan_weighted && value(fan_weight) > 1.0) fan_weight = T(1.0);
    if (fan_weighted && value(fan_weight) > 0.0) {
      c1[q.axis] = c1[q.axis] * (T(1.0) - fan_weight);
      c1 = closest_on_ellipsoid(ax, c1);
    }
  }

  w.n = shape::unit(cross(p12, p1 - c1));
  w.n4 = -dot(w.n, c1);
  w.r1 = std::abs(value(e1)) < 1e-4 ? p1 : tangent_point(a, p1, w.n, w.n4, start1);
  w.r2 = std::abs(value(e2)) < 1e-4 ? p2 : tangent_point(a, p2, w.n, w.n4, start2);

  V3<T> first, last;
  w.pieces = chord_sum(a, factor, w, &first, &last);
  if (q.constrained() && w.pieces >= 2) {
    // A wrap the wrong way: the first or last chord turns back towards its end point.
    const bool back1 = value(dot(shape::unit(p1 - w.r1), shape::unit(first - w.r1))) > 0.0;
    const bool back2 = value(dot(shape::unit(p2 - w.r2), shape::unit(last - w.r2))) > 0.0;
    if (back1 || back2) {
      w.far = true;
      w.pieces = chord_sum(a, factor, w, &first, &last);
    }
  }
  w.r1 = w.r1 / T(factor);
  w.r2 = w.r2 / T(factor);
  w.arc = w.arc / T(factor);
  w.code = WrapCode::Mandatory;
  return w;
}

}  // namespace

WrapSolution wrap_ellipsoid(const WrapObject& object, WrapMethod method, const Eigen::Vector3d& p1,
                            const Eigen::Vector3d& p2) {
  WrapSolution out;
  // Decide with values first: the derivatives are carried only for a wrap.
  const EllipsoidWrap<double> plain =
      construct(object, method, V3<double>::from(p1), V3<double>::from(p2));
  out.code = plain.code;
  if (!out.wraps()) return out;
  V3<Dual> d1, d2;
  shape::seed(p1, p2, d1, d2);
  const EllipsoidWrap<Dual> w = construct(object, method, d1, d2);
  out.code = w.code;
  out.r1 = value(w.r1);
  out.r2 = value(w.r2);
  out.arc = w.arc.v;
  out.dr1 = shape::jacobian(w.r1);
  out.dr2 = shape::jacobian(w.r2);
  out.darc = w.arc.d.transpose();
  out.pieces = w.pieces;
  out.far_side = w.far;
  out.stationary = false;
  return out;
}

void ellipsoid_arc_points(const WrapObject& object, WrapMethod method, const Eigen::Vector3d& p1,
                          const Eigen::Vector3d& p2, const WrapSolution& solution, int count,
                          Eigen::Vector3d* out) {
  if (count < 1) return;
  const EllipsoidWrap<double> w =
      construct(object, method, V3<double>::from(p1), V3<double>::from(p2));
  if (!(w.code == WrapCode::Mandatory) || count < 2) {
    for (int i = 0; i < count; ++i) {
      const double t = count > 1 ? double(i) / (count - 1) : 0.0;
      out[i] = (1 - t) * solution.r1 + t * solution.r2;
    }
    return;
  }
  const Eigen::Vector3d& dims = object.dimensions;
  const double factor = 3.0 / (dims[0] + dims[1] + dims[2]);
  const double a[3] = {dims[0] * factor, dims[1] * factor, dims[2] * factor};
  const V3<double> r1 = w.r1 * factor, r2 = w.r2 * factor;
  const Sweep<double> s = sweep_of(r1, r2, w.n, w.n4, w.far);
  out[0] = solution.r1;
  for (int i = 1; i + 1 < count; ++i)
    out[i] = value(sweep_point(a, s, s.turn * (double(i) / (count - 1)))) / factor;
  out[count - 1] = solution.r2;
}

}  // namespace reconsim::wrap
