// Placeholders so the tree links while the shapes are written (each is replaced by
// its own file, WrapCylinder.cpp, WrapSphere.cpp, ...). Every one says "no wrap".
#include "reconsim/model/wrap/WrapShapes.h"

#include <Eigen/Geometry>

namespace reconsim::wrap {

WrapSolution wrap_cylinder(const WrapObject&, const Eigen::Vector3d&, const Eigen::Vector3d&,
                           CylinderTangents) {
  return {};
}
WrapSolution wrap_ellipsoid(const WrapObject&, WrapMethod, const Eigen::Vector3d&,
                            const Eigen::Vector3d&) {
  return {};
}
WrapSolution wrap_torus(const WrapObject&, const Eigen::Vector3d&, const Eigen::Vector3d&,
                        CylinderTangents) {
  return {};
}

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

void wrap_arc_points(const WrapObject&, WrapMethod, const Eigen::Vector3d&, const Eigen::Vector3d&,
                     const WrapSolution& solution, int count, Eigen::Vector3d* out) {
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
