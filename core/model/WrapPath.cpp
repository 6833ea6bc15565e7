#include "reconsim/model/WrapPath.h"

#include "reconsim/model/MusclePath.h"

namespace reconsim {

// Placeholder until the wrapped path lands: no contacts, straight lines.
std::vector<WrapContact> wrap_contacts(const Model&, int, const State&) { return {}; }

void muscle_path_polyline(const Model& model, int muscle, const State& state,
                          std::vector<Eigen::Vector3d>& out, double) {
  out.clear();
  for (const PathPoint& point : model.muscles[muscle].points) {
    if (is_point_active(point, state)) out.push_back(point_in_root(model, point, state));
  }
}

}  // namespace reconsim
