// What every shape shares: the dispatch on the object's shape, the points along an
// arc for drawing, and the wrap frame's rotation.
#include "reconsim/model/wrap/WrapShapes.h"

#include <Eigen/Geometry>

#include "reconsim/model/wrap/ArcPoints.h"

namespace reconsim::wrap {

WrapSolution wrap_segment(const WrapObject& object, WrapMethod method, const Eigen::Vector3d& p1,
                          const Eigen::Vector3d& p2, CylinderTangents tangents) {
  switch (object.shape) {
    case WrapShape::Sphere: return wrap_sphere(object, p1, p2);
    case WrapShape::Cylinder: return wrap_cylinder(object, p1, p2, tangents);
    case WrapShape::Ellipsoid: return wrap_ellipsoid(object, method, p1, p2);
    case WrapShape::Torus: return wrap_torus(object, p1, p2, tangents);
  }
  return {};
}

void wrap_arc_points(const WrapObject& object, WrapMethod, const Eigen::Vector3d&,
                     const Eigen::Vector3d&, const WrapSolution& solution, int count,
                     Eigen::Vector3d* out) {
  if (count < 1) return;
  if (object.shape == WrapShape::Cylinder) {
    cylinder_arc_points(solution, count, out);
    return;
  }
  // The other shapes draw their arc as the chord until their own points are given.
  for (int i = 0; i < count; ++i) {
    const double t = count > 1 ? double(i) / (count - 1) : 0.0;
    out[i] = (1 - t) * solution.r1 + t * solution.r2;
  }
}

Eigen::Matrix3d wrap_rotation(const WrapObject& object) {
  const Eigen::Vector3d& a = object.xyz_body_rotation;
  return (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

}  // namespace reconsim::wrap
