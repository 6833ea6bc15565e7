// A segment over a torus, as OpenSim's WrapTorus::wrapLine builds it: find where the
// line P1P2 passes nearest the ring (the tube's centre circle), stand a cylinder of
// the tube's radius there along the ring's tangent, and wrap over the side of it
// that faces the torus's centre (the muscle runs through the hole, over the inner
// side of the tube).
//
// Where ReconSim differs from OpenSim:
//  * the nearest line point is the exact minimiser of the distance to the ring (a
//    damped Newton from each end, to machine precision). OpenSim's residual is twice
//    the derivative of the distance's ring term (so it finds the point nearest a
//    circle of twice the ring's radius) and its solver stops at a tolerance of 1e-4;
//  * when the inner cylinder does not wrap, neither does the torus (OpenSim still
//    says "wrapped", with tangent points left from an earlier call);
//  * derivatives include the motion of the cylinder with P1 and P2, so the torus is
//    not stationary even with geodesic cylinders.
#include <cmath>

#include "reconsim/model/wrap/ShapeArcs.h"
#include "reconsim/model/wrap/ShapeDual.h"
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

using shape::Dual;
using shape::sign_of;
using shape::V3;
using shape::value;

namespace {

// OpenSim's stand-in for an infinite cylinder.
constexpr double kCylinderLength = 10000.0;

// Along the line x(u) = P1 + u (P2 - P1): the squared distance f from x to the
// ring of radius R in z = 0, and its first and second derivatives in u.
template <class T>
void ring_distance(const V3<T>& p1, const V3<T>& p2, const T& u, double ring, T& f, T& g, T& h) {
  using std::sqrt;
  const V3<T> d = p2 - p1;
  const V3<T> x = p1 + d * u;
  const T rho = sqrt(x[0] * x[0] + x[1] * x[1]);
  const T rho1 = (x[0] * d[0] + x[1] * d[1]) / rho;
  const T rho2 = (d[0] * d[0] + d[1] * d[1] - rho1 * rho1) / rho;
  f = dot(x, x) + ring * ring - rho * (2.0 * ring);
  g = dot(x, d) * 2.0 - rho1 * (2.0 * ring);
  h = dot(d, d) * 2.0 - rho2 * (2.0 * ring);
}

// A local minimum of the squared distance from u0 downhill: Newton where f is
// convex, a gradient step otherwise, halved until f does not grow.
double descend(const V3<double>& p1, const V3<double>& p2, double ring, double u) {
  const double scale = 2.0 * dot(p2 - p1, p2 - p1);
  for (int it = 0; it < 200; ++it) {
    double f, g, h;
    ring_distance(p1, p2, u, ring, f, g, h);
    if (g == 0.0 || !std::isfinite(f)) break;
    double step = h > 0.0 ? -g / h : -g / scale;
    for (int k = 0; k < 60; ++k) {
      double f2, g2, h2;
      ring_distance(p1, p2, u + step, ring, f2, g2, h2);
      if (std::isfinite(f2) && f2 <= f) break;
      step *= 0.5;
    }
    u += step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(u))) break;
  }
  return u;
}

// The line parameter of the point nearest the ring, searched from P1 and from P2;
// false when a quadrant allows neither.
bool nearest_on_line(const WrapObject& object, const Eigen::Vector3d& p1,
                     const Eigen::Vector3d& p2, double& u) {
  const V3<double> a = V3<double>::from(p1), b = V3<double>::from(p2);
  const double ring = object.outer_radius;
  const double ua = descend(a, b, ring, 0.0), ub = descend(a, b, ring, 1.0);
  double fa, fb, g, h;
  ring_distance(a, b, ua, ring, fa, g, h);
  ring_distance(a, b, ub, ring, fb, g, h);
  const WrapQuadrant& q = object.quadrant;
  if (q.constrained()) {
    const bool side_a = sign_of(p1[q.axis] + ua * (p2 - p1)[q.axis]) == q.sign;
    const bool side_b = sign_of(p1[q.axis] + ub * (p2 - p1)[q.axis]) == q.sign;
    if (side_a && side_b) {
      u = fa < fb ? ua : ub;
    } else if (side_a) {
      u = ua;
    } else if (side_b) {
      u = ub;
    } else {
      return false;
    }
    return true;
  }
  u = fa < fb ? ua : ub;
  return true;
}

// The inner cylinder's frame in the torus's: x towards the torus's centre, y = -z
// of the torus, z = x cross y along the ring; `centre` on the ring.
template <class T>
struct CylinderFrame {
  V3<T> axis[3];
  V3<T> centre;
  V3<T> to_cylinder(const V3<T>& p) const {
    const V3<T> r = p - centre;
    return {dot(axis[0], r), dot(axis[1], r), dot(axis[2], r)};
  }
  V3<T> to_torus(const V3<T>& p) const {
    return axis[0] * p[0] + axis[1] * p[1] + axis[2] * p[2] + centre;
  }
};

template <class T>
CylinderFrame<T> frame_at(const V3<T>& p1, const V3<T>& p2, const T& u, double ring) {
  using std::sqrt;
  const V3<T> x = p1 + (p2 - p1) * u;
  const T rho = sqrt(x[0] * x[0] + x[1] * x[1]);
  CylinderFrame<T> c;
  c.axis[0] = V3<T>(-x[0] / rho, -x[1] / rho, T(0.0));
  c.axis[1] = V3<T>(T(0.0), T(0.0), T(-1.0));
  c.axis[2] = cross(c.axis[0], c.axis[1]);
  c.centre = c.axis[0] * T(-ring);
  return c;
}

WrapObject inner_cylinder(const WrapObject& torus) {
  WrapObject cylinder;
  cylinder.name = torus.name;
  cylinder.shape = WrapShape::Cylinder;
  cylinder.radius = torus.inner_radius;
  cylinder.length = kCylinderLength;
  cylinder.quadrant = WrapQuadrant{0, +1};
  return cylinder;
}

}  // namespace

WrapSolution wrap_torus(const WrapObject& object, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2, CylinderTangents tangents) {
  WrapSolution out;
  double u = 0.0;
  if (!nearest_on_line(object, p1, p2, u)) return out;
  const double ring = object.outer_radius;

  // The line parameter as a function of P1 and P2: one Newton step on duals at the
  // converged root moves its value by rounding only and gives du = -g_P / g_u.
  V3<Dual> d1, d2;
  shape::seed(p1, p2, d1, d2);
  Dual f, g, h;
  ring_distance(d1, d2, Dual(u), ring, f, g, h);
  const Dual ud = Dual(u) - g / h;
  const CylinderFrame<Dual> frame = frame_at(d1, d2, ud, ring);
  const V3<Dual> c1 = frame.to_cylinder(d1), c2 = frame.to_cylinder(d2);

  const WrapObject cylinder = inner_cylinder(object);
  const WrapSolution local = wrap_cylinder(cylinder, value(c1), value(c2), tangents);
  out.code = local.code;
  if (!local.wraps()) return out;

  // Chain the cylinder's derivatives (with respect to its own end points) through
  // the end points' dependence on P1 and P2, then carry the frame's motion.
  Eigen::Matrix<double, 6, 6> ends;
  ends.topRows<3>() = shape::jacobian(c1);
  ends.bottomRows<3>() = shape::jacobian(c2);
  const Eigen::Matrix<double, 3, 6> dr1 = local.dr1 * ends, dr2 = local.dr2 * ends;
  V3<Dual> r1c, r2c;
  for (int i = 0; i < 3; ++i) {
    r1c[i] = Dual(local.r1[i], dr1.row(i).transpose());
    r2c[i] = Dual(local.r2[i], dr2.row(i).transpose());
  }
  const V3<Dual> r1 = frame.to_torus(r1c), r2 = frame.to_torus(r2c);
  out.code = WrapCode::Wrapped;  // OpenSim's torus is always a candidate
  out.r1 = value(r1);
  out.r2 = value(r2);
  out.arc = local.arc;
  out.dr1 = shape::jacobian(r1);
  out.dr2 = shape::jacobian(r2);
  out.darc = local.darc * ends;
  out.far_side = local.far_side;
  out.stationary = false;  // the cylinder moves with P1 and P2
  return out;
}

void torus_arc_points(const WrapObject& object, const Eigen::Vector3d& p1,
                      const Eigen::Vector3d& p2, const WrapSolution& solution, int count,
                      Eigen::Vector3d* out) {
  if (count < 1) return;
  double u = 0.0;
  if (!nearest_on_line(object, p1, p2, u)) {
    for (int i = 0; i < count; ++i) {
      const double t = count > 1 ? double(i) / (count - 1) : 0.0;
      out[i] = (1 - t) * solution.r1 + t * solution.r2;
    }
    return;
  }
  const CylinderFrame<double> frame =
      frame_at(V3<double>::from(p1), V3<double>::from(p2), u, object.outer_radius);
  WrapSolution local = solution;
  local.r1 = value(frame.to_cylinder(V3<double>::from(solution.r1)));
  local.r2 = value(frame.to_cylinder(V3<double>::from(solution.r2)));
  const Eigen::Vector3d c1 = value(frame.to_cylinder(V3<double>::from(p1)));
  const Eigen::Vector3d c2 = value(frame.to_cylinder(V3<double>::from(p2)));
  wrap_arc_points(inner_cylinder(object), WrapMethod::Hybrid, c1, c2, local, count, out);
  for (int i = 0; i < count; ++i) out[i] = value(frame.to_torus(V3<double>::from(out[i])));
  out[0] = solution.r1;
  if (count > 1) out[count - 1] = solution.r2;
}

}  // namespace reconsim::wrap
