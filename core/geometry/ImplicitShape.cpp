#include "reconsim/geometry/ImplicitShape.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace reconsim {

namespace {

// Polynomial smooth minimum (quadratic fillet of width k): equals min(a, b) once a and b
// differ by more than k, and is smooth everywhere.
double smooth_min(double a, double b, double k) {
  if (k <= 0.0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

double smooth_max(double a, double b, double k) {
  return -smooth_min(-a, -b, k);
}

}  // namespace

Eigen::Matrix3d frame_from(const Eigen::Vector3d& first, const Eigen::Vector3d& second_hint) {
  const Eigen::Vector3d x = first / std::sqrt(first.squaredNorm());
  Eigen::Vector3d y = second_hint - x * x.dot(second_hint);
  y /= std::sqrt(y.squaredNorm());
  Eigen::Matrix3d axes;
  axes.col(0) = x;
  axes.col(1) = y;
  axes.col(2) = x.cross(y);
  return axes;
}

double distance_to(const Capsule& capsule, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = capsule.b - capsule.a;
  const double length2 = ab.squaredNorm();
  double t = length2 > 0.0 ? (p - capsule.a).dot(ab) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  // Radius interpolated at the projection: exact for a cylinder-like capsule, a slight
  // overestimate of the distance for a strongly tapered one, which only softens the cone.
  const double radius = capsule.radius_a + t * (capsule.radius_b - capsule.radius_a);
  return std::sqrt((p - (capsule.a + t * ab)).squaredNorm()) - radius;
}

double distance_to(const Ellipsoid& ellipsoid, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = ellipsoid.axes.transpose() * (p - ellipsoid.center);
  const Eigen::Vector3d scaled = q.cwiseQuotient(ellipsoid.radii);
  const Eigen::Vector3d scaled2 = scaled.cwiseQuotient(ellipsoid.radii);
  const double k0 = std::sqrt(scaled.squaredNorm());
  const double k1 = std::sqrt(scaled2.squaredNorm());
  if (k1 == 0.0) return -ellipsoid.radii.minCoeff();
  // Quilez's first-order estimate: exact on the surface, a good distance near it.
  return k0 * (k0 - 1.0) / k1;
}

void ImplicitShape::add(const Capsule& capsule, double blend) {
  parts_.push_back(Part{Kind::Capsule, false, blend, capsule, {}});
}
void ImplicitShape::add(const Ellipsoid& ellipsoid, double blend) {
  parts_.push_back(Part{Kind::Ellipsoid, false, blend, {}, ellipsoid});
}
void ImplicitShape::subtract(const Capsule& capsule, double blend) {
  parts_.push_back(Part{Kind::Capsule, true, blend, capsule, {}});
}
void ImplicitShape::subtract(const Ellipsoid& ellipsoid, double blend) {
  parts_.push_back(Part{Kind::Ellipsoid, true, blend, {}, ellipsoid});
}

double ImplicitShape::distance(const Eigen::Vector3d& p) const {
  double d = 1e9;
  bool first = true;
  for (const Part& part : parts_) {
    const double e =
        part.kind == Kind::Capsule ? distance_to(part.capsule, p) : distance_to(part.ellipsoid, p);
    if (part.carve) {
      d = smooth_max(d, -e, part.blend);
    } else {
      d = first ? e : smooth_min(d, e, part.blend);
      first = false;
    }
  }
  return d;
}

void ImplicitShape::bounds(Eigen::Vector3d& low, Eigen::Vector3d& high) const {
  low = Eigen::Vector3d::Constant(1e9);
  high = Eigen::Vector3d::Constant(-1e9);
  for (const Part& part : parts_) {
    if (part.carve) continue;
    Eigen::Vector3d lo;
    Eigen::Vector3d hi;
    if (part.kind == Kind::Capsule) {
      const Capsule& c = part.capsule;
      lo = (c.a.array() - c.radius_a).min(c.b.array() - c.radius_b);
      hi = (c.a.array() + c.radius_a).max(c.b.array() + c.radius_b);
    } else {
      const Ellipsoid& e = part.ellipsoid;
      const Eigen::Vector3d half = e.axes.cwiseAbs() * e.radii;
      lo = e.center - half;
      hi = e.center + half;
    }
    // A smooth union can bulge past both parts by up to a quarter of its blend.
    low = low.cwiseMin(lo - Eigen::Vector3d::Constant(part.blend * 0.25));
    high = high.cwiseMax(hi + Eigen::Vector3d::Constant(part.blend * 0.25));
  }
}

}  // namespace reconsim
