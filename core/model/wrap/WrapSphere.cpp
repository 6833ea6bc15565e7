// A segment over a sphere, as OpenSim's WrapSphere::wrapLine does it: the path lies
// in the plane of P1, P2 and the centre, tangent to the great circle there, with the
// quadrant choosing the side. Two differences, both where OpenSim is ill defined:
// a line through the centre gets a fixed plane (OpenSim reuses the previous call's
// tangent points), and a far-side wrap has a positive arc (OpenSim's is negative).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "reconsim/model/wrap/ShapeArcs.h"
#include "reconsim/model/wrap/ShapeDual.h"
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

using shape::Dual;
using shape::sign_of;
using shape::V3;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The normal of the wrapping plane. OpenSim's is unit(unit(P1 - P2) x unit(P2)); when
// that is shorter than 1e-5 the line passes (nearly) through the centre, every plane
// through the line is as good, and ReconSim takes the one holding the quadrant's axis
// (so the path can pass on that side) or, without a quadrant or along it, the
// coordinate axis most normal to the line.
template <class T>
V3<T> plane_normal(const V3<T>& p1, const V3<T>& p2, const WrapQuadrant& quadrant,
                   bool* through_centre = nullptr) {
  const V3<T> d = shape::unit(p1 - p2);
  const V3<T> h = cross(d, shape::unit(p2));
  const bool central = shape::value(shape::norm(h)) < 1e-5;
  if (through_centre) *through_centre = central;
  if (!central) return shape::unit(h);
  const Eigen::Vector3d dv = shape::value(d);
  int axis = 0;
  if (quadrant.constrained() && std::abs(dv[quadrant.axis]) < 0.9) {
    axis = quadrant.axis;
  } else {
    for (int i = 1; i < 3; ++i)
      if (std::abs(dv[i]) < std::abs(dv[axis])) axis = i;
  }
  V3<T> e;
  e[axis] = T(1.0);
  return shape::unit(cross(d, e));
}

// The two points where lines from P touch the circle of radius r in the plane of
// normal n through the centre: P moved sqrt(|P|^2 - r^2) towards the centre, turned
// by asin(r/|P|) either way about n.
template <class T>
void tangent_candidates(const V3<T>& p, const V3<T>& n, double r, V3<T>& a, V3<T>& b) {
  using std::sqrt;
  const T dist = shape::norm(p);
  const V3<T> y = shape::unit(-p);
  const V3<T> z = cross(n, y);
  const T sin_a = T(r) / dist;
  const T cos_a = sqrt(T(1.0) - sin_a * sin_a);
  const T reach = dist * cos_a;
  a = p + (y * cos_a - z * sin_a) * reach;
  b = p + (y * cos_a + z * sin_a) * reach;
}

// The sphere's construction on scalars T (double for drawing, Dual for derivatives).
template <class T>
struct SphereWrap {
  V3<T> r1, r2;
  T arc;
  bool far = false;
  bool mandatory = false;
};

template <class T>
SphereWrap<T> construct(const WrapObject& object, const V3<T>& p1, const V3<T>& p2) {
  const double r = object.radius;
  const WrapQuadrant& q = object.quadrant;
  bool through_centre = false;
  const V3<T> n = plane_normal(p1, p2, q, &through_centre);
  V3<T> r1a, r1b, r2a, r2b;
  tangent_candidates(p1, n, r, r1a, r1b);
  tangent_candidates(p2, n, r, r2a, r2b);
  const V3<T> u1a = shape::unit(r1a), u1b = shape::unit(r1b);
  const V3<T> u2a = shape::unit(r2a), u2b = shape::unit(r2b);

  // The pair nearest in angle (OpenSim's order of strict comparisons); the
  // others are what the quadrant may switch to.
  const double j1 = shape::value(dot(u1a, u2a)), j2 = shape::value(dot(u1a, u2b));
  const double j3 = shape::value(dot(u1b, u2a)), j4 = shape::value(dot(u1b, u2b));
  SphereWrap<T> w;
  const V3<T>*other1, *other2;
  if (j1 > j2 && j1 > j3 && j1 > j4) {
    w.r1 = r1a, w.r2 = r2a, other1 = &r1b, other2 = &r2b;
  } else if (j2 > j3 && j2 > j4) {
    w.r1 = r1a, w.r2 = r2b, other1 = &r1b, other2 = &r2a;
  } else if (j3 > j4) {
    w.r1 = r1b, w.r2 = r2a, other1 = &r1a, other2 = &r2b;
  } else {
    w.r1 = r1b, w.r2 = r2b, other1 = &r1a, other2 = &r2a;
  }

  if (q.constrained()) {
    const int k = q.axis;
    const bool side1 = sign_of(shape::value(p1[k])) == q.sign;
    const bool side2 = sign_of(shape::value(p2[k])) == q.sign;
    // The segment crosses the sphere (checked before), so an end on the allowed
    // side makes the wrap mandatory; with neither, it stays a candidate.
    w.mandatory = side1 || side2;
    if (!(side1 && side2) && through_centre) {
      // The plane holds the quadrant's axis and the two candidates of each end
      // mirror each other across the line: take the one on the allowed side (the
      // heuristic below would see a tie).
      const auto allowed = [&](const V3<T>& r) { return shape::value(r[k]) * q.sign; };
      w.r1 = allowed(r1a) >= allowed(r1b) ? r1a : r1b;
      w.r2 = allowed(r2a) >= allowed(r2b) ? r2a : r2b;
      const V3<T> legs = (w.r1 - p1) + (w.r2 - p2);
      w.far = shape::value(dot(legs, w.r1 + w.r2)) < 0.0;
    } else if (!(side1 && side2)) {
      // For each end the candidate facing the far side of the centre from the
      // two points, then both switched if the path would leave on the wrong side.
      const V3<T> towards = shape::unit(-p1 - p2);
      if (shape::value(dot(u1a, towards)) > shape::value(dot(u1b, towards))) {
        w.r1 = r1a, other1 = &r1b;
      } else {
        w.r1 = r1b, other1 = &r1a;
      }
      if (shape::value(dot(u2a, towards)) > shape::value(dot(u2b, towards))) {
        w.r2 = r2a, other2 = &r2b;
      } else {
        w.r2 = r2b, other2 = &r2a;
      }
      const V3<T> legs = (w.r1 - p1) + (w.r2 - p2);
      if (shape::value(legs[k]) * q.sign < 0.0) {
        w.r1 = *other1;
        w.r2 = *other2;
      }
      const V3<T> legs2 = (w.r1 - p1) + (w.r2 - p2);
      w.far = shape::value(dot(legs2, w.r1 + w.r2)) < 0.0;
    }
  }
  const T theta = shape::angle_between(w.r1, w.r2);
  w.arc = (w.far ? T(2.0 * kPi) - theta : theta) * T(r);
  return w;
}

// Whether the path P1 -> r1 -> arc -> r2 -> P2 is a geodesic: both straight pieces
// run into the great circle in one sense of turning about n, and the arc is the
// angle from r1 to r2 in that sense. Then the length is stationary in the tangent
// points (a great-circle path tangent at both ends).
bool is_geodesic(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& n,
                 const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double arc, double r) {
  const double s1 = n.dot(r1.cross(r1 - p1));
  const double s2 = n.dot(r2.cross(p2 - r2));
  if ((s1 >= 0.0) != (s2 >= 0.0)) return false;
  const double psi = std::atan2(n.dot(r1.cross(r2)), r1.dot(r2));
  const double sense = s1 >= 0.0 ? 1.0 : -1.0;
  const double turned = sense * psi >= 0.0 ? std::abs(psi) : 2.0 * kPi - std::abs(psi);
  return std::abs(turned * r - arc) <= 1e-9 * std::max(1.0, arc);
}

}  // namespace

WrapSolution wrap_sphere(const WrapObject& object, const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& p2) {
  WrapSolution out;
  const double r = object.radius;
  if (p1.norm() < r || p2.norm() < r) {
    out.code = WrapCode::Inside;
    return out;
  }
  // Both crossings of the line P2 + l (P1 - P2) with the sphere within the segment.
  const Eigen::Vector3d d = p1 - p2;
  const double a = d.squaredNorm(), b = 2.0 * p2.dot(d), c = p2.squaredNorm() - r * r;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0 || a == 0.0) return out;
  const double l1 = (-b + std::sqrt(disc)) / (2.0 * a), l2 = (-b - std::sqrt(disc)) / (2.0 * a);
  if (!(0.0 < l1 && l1 < 1.0) || !(0.0 < l2 && l2 < 1.0)) return out;

  V3<Dual> d1, d2;
  shape::seed(p1, p2, d1, d2);
  const SphereWrap<Dual> w = construct(object, d1, d2);
  out.code = w.mandatory ? WrapCode::Mandatory : WrapCode::Wrapped;
  out.r1 = shape::value(w.r1);
  out.r2 = shape::value(w.r2);
  out.arc = w.arc.v;
  out.dr1 = shape::jacobian(w.r1);
  out.dr2 = shape::jacobian(w.r2);
  out.darc = w.arc.d.transpose();
  out.far_side = w.far;
  const Eigen::Vector3d n =
      shape::value(plane_normal(V3<double>::from(p1), V3<double>::from(p2), object.quadrant));
  out.stationary = is_geodesic(p1, p2, n, out.r1, out.r2, out.arc, r);
  return out;
}

void sphere_arc_points(const WrapObject& object, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& p2, const WrapSolution& solution, int count,
                       Eigen::Vector3d* out) {
  if (count < 1) return;
  const double r = object.radius;
  const Eigen::Vector3d n =
      shape::value(plane_normal(V3<double>::from(p1), V3<double>::from(p2), object.quadrant));
  const Eigen::Vector3d u1 = solution.r1.normalized();
  const Eigen::Vector3d across = n.cross(u1);
  // The signed angle from r1 to r2 about n, then the long way round if far.
  double psi = std::atan2(n.dot(solution.r1.cross(solution.r2)), solution.r1.dot(solution.r2));
  if (solution.far_side) psi -= (psi >= 0.0 ? 2.0 : -2.0) * kPi;
  for (int i = 0; i < count; ++i) {
    const double t = count > 1 ? double(i) / (count - 1) : 0.0;
    out[i] = r * (std::cos(t * psi) * u1 + std::sin(t * psi) * across);
  }
  out[0] = solution.r1;
  if (count > 1) out[count - 1] = solution.r2;
}

}  // namespace reconsim::wrap
