#include "reconsim/surgery/AttachToBone.h"

#include <stdexcept>

#include "reconsim/model/MeshClosestPoint.h"

namespace reconsim {

MovePathPoint attach_point_to_bone(const Model& model, const std::vector<BoneMesh>& bones,
                                   const std::string& muscle, int index) {
  const int m = model.find_muscle(muscle);
  if (m < 0) throw std::invalid_argument("unknown muscle '" + muscle + "'");
  const Muscle& mus = model.muscles[m];
  if (index < 0 || index >= static_cast<int>(mus.points.size())) {
    throw std::invalid_argument("muscle " + muscle + " has no point " + std::to_string(index + 1) +
                                " (it has " + std::to_string(mus.points.size()) + ")");
  }
  const PathPoint& point = mus.points[index];
  const int segment = point.segment;
  const std::string segment_name = segment >= 0 && segment < static_cast<int>(model.segments.size())
                                       ? model.segments[segment].name
                                       : std::to_string(segment);
  bool any_polygon = false;
  for (const BoneMesh& bone : bones) any_polygon = any_polygon || !bone.polygons.empty();
  if (!any_polygon) {
    throw std::invalid_argument("point " + std::to_string(index + 1) + " of " + muscle +
                                " is on segment " + segment_name +
                                ", which has no bone surface to attach it to");
  }
  const SurfacePoint on_bone = MeshClosestPoint(bones).closest(point.position);
  return MovePathPoint{muscle, index, on_bone.point};
}

}  // namespace reconsim
