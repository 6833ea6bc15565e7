// The cylinder: OpenSim 4.6's WrapCylinder::wrapLine, rewritten from its description
// (docs/wrapping.md). The axis is the wrap frame's z, the cylinder centred at the
// origin, `length` long. Written once over a scalar type and run on doubles (the
// value, and the cheap "no wrap" answer) and then, for a segment that wraps, on
// 6-partial duals, which give the exact derivatives of r1, r2 and the arc.
#include <cmath>

#include "reconsim/model/wrap/Dual.h"
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The line-plane intersection's tolerance (OpenSim's LINE_EPSILON).
constexpr double kLineEpsilon = 1e-5;
// OpenSim samples its helix every 2 mm and adjusts the tangent points only from the
// second sample on: an arc under 4 mm is left as constructed.
constexpr double kHelixStep = 0.002;

// OpenSim's DSIGN: zero counts as positive.
int sign_of(double v) { return v >= 0 ? 1 : -1; }

template <class T>
struct CylinderPath {
  WrapCode code = WrapCode::NoWrap;
  V3<T> r1, r2;
  T arc = T(0.0);
  bool long_wrap = false;
  bool geodesic = false;
};

// Where the axis-parallel line through `r` (from r - 10 z to r + 10 z) meets the plane
// n . x + d = 0; false when it is (nearly) parallel or meets it off that segment.
template <class T>
bool slide_onto_plane(const V3<T>& r, const V3<T>& n, const T& d, V3<T>& out) {
  const V3<T> a(r.x, r.y, r.z - 10.0);
  const T along = n.z * 20.0;  // n . (b - a)
  if (std::abs(value_of(along)) < kLineEpsilon) return false;
  const T t = -(n.dot(a) + d) / along;
  if (value_of(t) < -kLineEpsilon || value_of(t) > 1.0 + kLineEpsilon) return false;
  out = V3<T>(r.x, r.y, a.z + t * 20.0);
  return true;
}

template <class T>
CylinderPath<T> cylinder_path(const V3<T>& p1, const V3<T>& p2, double radius, double length,
                              const WrapQuadrant& quadrant, CylinderTangents tangents) {
  using std::abs;
  using std::sqrt;
  CylinderPath<T> out;
  const double rr = radius * radius;

  // 1. An end within the radius of the infinite axis: this segment never wraps.
  const T d1_squared = p1.x * p1.x + p1.y * p1.y;
  const T d2_squared = p2.x * p2.x + p2.y * p2.y;
  if (value_of(d1_squared) < rr || value_of(d2_squared) < rr) {
    out.code = WrapCode::Inside;
    return out;
  }

  // 2. Does the line cross the (infinite) cylinder between P1 and P2? The closest
  // point of the line to the axis is where its projection on the xy plane is
  // nearest the origin. A line parallel to the axis never crosses.
  const V3<T> u = p2 - p1;
  const double u_xy = value_of(u.x * u.x + u.y * u.y);
  bool hit = false;
  double n12_axis_value = value_of(p1[quadrant.axis]);
  if (u_xy > 0) {
    const double t12 = -value_of(p1.x * u.x + p1.y * u.y) / u_xy;
    const double nx = value_of(p1.x) + t12 * value_of(u.x);
    const double ny = value_of(p1.y) + t12 * value_of(u.y);
    hit = nx * nx + ny * ny < rr && t12 > 0.0 && t12 < 1.0;
    n12_axis_value = value_of(p1[quadrant.axis]) + t12 * value_of(u[quadrant.axis]);
  }
  const bool constrained = quadrant.constrained();
  const int axis = quadrant.axis, sign = quadrant.sign;
  out.code = WrapCode::Wrapped;
  if (!constrained) {
    if (!hit) {
      out.code = WrapCode::NoWrap;
      return out;
    }
    out.code = WrapCode::Mandatory;
  }

  // 3. The exact tangent points of the cross-section circle seen from each end,
  // a (counter-clockwise of the radial direction) and b.
  const T d1 = sqrt(d1_squared), d2 = sqrt(d2_squared);
  const V3<T> v1(p1.x / d1, p1.y / d1, T(0.0)), v2(p2.x / d2, p2.y / d2, T(0.0));
  const T k1 = rr / d1, k2 = rr / d2;
  const T h1 = sqrt(rr - k1 * k1), h2 = sqrt(rr - k2 * k2);
  const V3<T> a1(T(0.0), T(0.0), p1.z), a2(T(0.0), T(0.0), p2.z);  // on the axis
  const V3<T> w1(-v1.y, v1.x, T(0.0)), w2(-v2.y, v2.x, T(0.0));     // z x v
  const V3<T> r1a = a1 + v1 * k1 + w1 * h1, r1b = a1 + v1 * k1 - w1 * h1;
  const V3<T> r2a = a2 + v2 * k2 + w2 * h2, r2b = a2 + v2 * k2 - w2 * h2;

  // 4. Which pair.
  bool far_side = false;
  if (constrained) {
    if (sign_of(value_of(p1[axis])) == sign || sign_of(value_of(p2[axis])) == sign) {
      if (hit) {
        out.code = WrapCode::Mandatory;
      } else if (sign_of(value_of(p1[axis])) != sign_of(value_of(p2[axis])) &&
                 sign_of(n12_axis_value) != sign) {
        out.code = WrapCode::Wrapped;
      } else {
        out.code = WrapCode::NoWrap;
        return out;
      }
    }
    const double alpha = value_of(angle_between(r1a - a1, r2b - a2));
    const double beta = value_of(angle_between(r1b - a1, r2a - a2));
    const bool A = sign_of(value_of(r1a[axis])) == sign;
    const bool B = sign_of(value_of(r1b[axis])) == sign;
    const bool Ra = sign_of(value_of(r2a[axis])) == sign;
    const bool Rb = sign_of(value_of(r2b[axis])) == sign;
    bool use_ab;  // (r1a, r2b), else (r1b, r2a)
    if (A && B) {
      use_ab = !Ra;
      far_side = Ra ? alpha <= beta : alpha > beta;
    } else if (A) {
      use_ab = true;
      far_side = alpha > beta;
    } else if (B) {
      use_ab = false;
      far_side = alpha <= beta;
    } else if (Ra) {
      use_ab = false;
      far_side = alpha <= beta;
    } else if (Rb) {
      use_ab = true;
      far_side = alpha > beta;
    } else {
      use_ab = alpha > beta;
      far_side = true;
    }
    out.r1 = use_ab ? r1a : r1b;
    out.r2 = use_ab ? r2b : r2a;
    const V3<T> toward = (out.r1 - p1) + (out.r2 - p2);
    const V3<T> radial = (out.r1 - a1) + (out.r2 - a2);
    out.long_wrap = value_of(toward.dot(radial)) < 0.0;
  } else {
    // The pair whose radial directions are closest; ties in the order aa, ab, ba, bb.
    const double ax = value_of(r1a.x - a1.x) / radius, ay = value_of(r1a.y - a1.y) / radius;
    const double bx = value_of(r1b.x - a1.x) / radius, by = value_of(r1b.y - a1.y) / radius;
    const double cx = value_of(r2a.x - a2.x) / radius, cy = value_of(r2a.y - a2.y) / radius;
    const double ex = value_of(r2b.x - a2.x) / radius, ey = value_of(r2b.y - a2.y) / radius;
    const double dot1 = ax * cx + ay * cy, dot2 = ax * ex + ay * ey;
    const double dot3 = bx * cx + by * cy, dot4 = bx * ex + by * ey;
    if (dot1 > dot2 && dot1 > dot3 && dot1 > dot4) {
      out.r1 = r1a, out.r2 = r2a;
    } else if (dot2 > dot3 && dot2 > dot4) {
      out.r1 = r1a, out.r2 = r2b;
    } else if (dot3 > dot4) {
      out.r1 = r1b, out.r2 = r2a;
    } else {
      out.r1 = r1b, out.r2 = r2b;
    }
  }
  const V3<T> r1_flat = out.r1, r2_flat = out.r2;

  // 5. Slide the tangent points along the axis onto the plane through P1, P2 and an
  // apex on the cylinder beneath the line (OpenSim's construction, not a tangency).
  {
    const T t = d1 / (d1 + d2);
    const V3<T> m = p1 + u * t;
    const V3<T> x(T(0.0), T(0.0), m.z);
    const V3<T> l1 = unit_or_zero(p1 - x), l2 = unit_or_zero(p2 - x);
    const V3<T> n = unit_or_zero(l1.cross(l2));
    const V3<T> vert1 = unit_or_zero(V3<T>(-n.y, n.x, T(0.0)));  // z x n
    const V3<T> vert2 = unit_or_zero(V3<T>(n.y, -n.x, T(0.0)));  // n x z
    const V3<T> apex1 = x + vert1 * radius, apex2 = x + vert2 * radius;
    const bool nearer1 = value_of((m - apex1).squared_norm()) < value_of((m - apex2).squared_norm());
    const V3<T>& apex = (nearer1 != far_side) ? apex1 : apex2;
    const V3<T> e1 = unit_or_zero(p1 - apex), e2 = unit_or_zero(p2 - apex);
    const V3<T> normal = unit_or_zero(e1.cross(e2));
    const T d = -p1.dot(normal);
    V3<T> slid;
    const double z1 = value_of(p1.z), z2 = value_of(p2.z);
    if (slide_onto_plane(out.r1, normal, d, slid) && z2 != 0.0 &&
        std::abs(value_of(slid.z) - z2) < std::abs(z1 - z2)) {
      out.r1 = slid;
    }
    if (slide_onto_plane(out.r2, normal, d, slid) && z1 != 0.0 &&
        std::abs(value_of(slid.z) - z1) < std::abs(z2 - z1)) {
      out.r2 = slid;
    }
  }

  // 6. A finite cylinder: no wrap when both tangent points are beyond its ends.
  const double half = 0.5 * length;
  const double z1 = value_of(out.r1.z), z2 = value_of(out.r2.z);
  if ((z1 < -half || z1 > half) && (z2 < -half || z2 > half)) {
    out.code = WrapCode::NoWrap;
    return out;
  }

  // 7. The helix between them.
  T theta = angle_between(V3<T>(out.r1.x, out.r1.y, T(0.0)), V3<T>(out.r2.x, out.r2.y, T(0.0)));
  if (out.long_wrap) theta = 2.0 * kPi - theta;
  const T arc_around = theta * radius;
  const T rise = abs(out.r2.z - out.r1.z);
  out.arc = sqrt(arc_around * arc_around + rise * rise);

  // 8. The shortest path: unroll the cylinder. The straight tangent lines and the arc
  // become one straight line of horizontal length s1 + r theta + s2, rising from
  // z(P1) to z(P2); the tangent points keep their places around the axis.
  if (tangents == CylinderTangents::Geodesic &&
      static_cast<int>(value_of(out.arc) / kHelixStep) >= 2) {
    const T s1 = sqrt(d1_squared - rr), s2 = sqrt(d2_squared - rr);
    const T horizontal = s1 + arc_around + s2;
    const T delta = p2.z - p1.z;
    out.r1 = V3<T>(r1_flat.x, r1_flat.y, p1.z + delta * s1 / horizontal);
    out.r2 = V3<T>(r2_flat.x, r2_flat.y, p1.z + delta * (s1 + arc_around) / horizontal);
    const T slope = delta / horizontal;
    out.arc = arc_around * sqrt(1.0 + slope * slope);
    out.geodesic = true;
  }
  return out;
}

V3<double> v3(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

WrapSolution wrap_cylinder(const WrapObject& object, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& p2, CylinderTangents tangents) {
  WrapSolution solution;
  const CylinderPath<double> plain =
      cylinder_path(v3(p1), v3(p2), object.radius, object.length, object.quadrant, tangents);
  solution.code = plain.code;
  if (!solution.wraps()) return solution;

  using D = Dual<6>;
  const V3<D> q1(D::variable(p1.x(), 0), D::variable(p1.y(), 1), D::variable(p1.z(), 2));
  const V3<D> q2(D::variable(p2.x(), 3), D::variable(p2.y(), 4), D::variable(p2.z(), 5));
  const CylinderPath<D> path =
      cylinder_path(q1, q2, object.radius, object.length, object.quadrant, tangents);
  for (int i = 0; i < 3; ++i) {
    solution.r1[i] = path.r1[i].v;
    solution.r2[i] = path.r2[i].v;
    for (int k = 0; k < 6; ++k) {
      solution.dr1(i, k) = path.r1[i].d[k];
      solution.dr2(i, k) = path.r2[i].d[k];
    }
  }
  solution.arc = path.arc.v;
  for (int k = 0; k < 6; ++k) solution.darc(0, k) = path.arc.d[k];
  solution.stationary = path.geodesic;
  solution.far_side = path.long_wrap;
  return solution;
}

// The helix from r1 to r2 round the axis, the short way unless the solution went
// the long way: evenly in angle and height.
void cylinder_arc_points(const WrapSolution& solution, int count, Eigen::Vector3d* out) {
  const Eigen::Vector3d& r1 = solution.r1;
  const Eigen::Vector3d& r2 = solution.r2;
  const double radius1 = std::hypot(r1.x(), r1.y()), radius2 = std::hypot(r2.x(), r2.y());
  const double phi1 = std::atan2(r1.y(), r1.x());
  double turn = std::atan2(r2.y(), r2.x()) - phi1;
  while (turn > kPi) turn -= 2 * kPi;
  while (turn <= -kPi) turn += 2 * kPi;
  if (solution.far_side) turn += turn > 0 ? -2 * kPi : 2 * kPi;
  for (int i = 0; i < count; ++i) {
    const double t = count > 1 ? double(i) / (count - 1) : 0.0;
    const double phi = phi1 + t * turn;
    const double radius = (1 - t) * radius1 + t * radius2;
    out[i] = Eigen::Vector3d(radius * std::cos(phi), radius * std::sin(phi),
                             (1 - t) * r1.z() + t * r2.z());
  }
  if (count > 1) {
    out[0] = r1;
    out[count - 1] = r2;
  }
}

}  // namespace reconsim::wrap
