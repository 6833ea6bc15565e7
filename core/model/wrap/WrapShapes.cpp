// What every shape shares: the dispatch on the object's shape, the points along an
// arc for drawing, and the wrap frame's rotation.
#include "reconsim/model/wrap/WrapShapes.h"

#include <Eigen/Geometry>

#include "reconsim/model/wrap/ArcPoints.h"
#include "reconsim/model/wrap/ShapeArcs.h"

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

WrapSolution wrap_segment_value(const WrapObject& object, WrapMethod method,
                                const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                CylinderTangents tangents) {
  if (object.shape == WrapShape::Cylinder) return cylinder_value(object, p1, p2, tangents);
  return wrap_segment(object, method, p1, p2, tangents);
}

void wrap_arc_points(const WrapObject& object, WrapMethod method, const Eigen::Vector3d& p1,
                     const Eigen::Vector3d& p2, const WrapSolution& solution, int count,
                     Eigen::Vector3d* out) {
  if (count < 1) return;
  switch (object.shape) {
    case WrapShape::Cylinder: cylinder_arc_points(solution, count, out); return;
    case WrapShape::Sphere: sphere_arc_points(object, p1, p2, solution, count, out); return;
    case WrapShape::Ellipsoid:
      ellipsoid_arc_points(object, method, p1, p2, solution, count, out);
      return;
    case WrapShape::Torus: torus_arc_points(object, p1, p2, solution, count, out); return;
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
