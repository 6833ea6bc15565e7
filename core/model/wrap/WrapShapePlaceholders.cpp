// Placeholders so the tree links while the shapes are written (each is replaced by
// its own file, WrapSphere.cpp, ...). Every one says "no wrap".
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

WrapSolution wrap_ellipsoid(const WrapObject&, WrapMethod, const Eigen::Vector3d&,
                            const Eigen::Vector3d&) {
  return {};
}
WrapSolution wrap_torus(const WrapObject&, const Eigen::Vector3d&, const Eigen::Vector3d&,
                        CylinderTangents) {
  return {};
}

}  // namespace reconsim::wrap
