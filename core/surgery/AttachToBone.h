// The muscle editor's "attach to bone" (Delp 1990, section 3.3): the edit that puts
// a path point on the surface of its segment's bones, at the surface point closest
// to where it is. The result is an ordinary MovePathPoint with exact numbers, so
// the procedure records and replays it without the bone files.
#pragma once

#include <string>
#include <vector>

#include "reconsim/model/BoneMesh.h"
#include "reconsim/model/Model.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim {

// `bones`: the meshes of the point's segment (io/SegmentSurface.h reads them), in
// that segment's frame, as the point's position is. `index` is 0-based. Throws
// std::invalid_argument for an unknown muscle, a point index out of range, or no
// bone mesh with polygons.
MovePathPoint attach_point_to_bone(const Model& model, const std::vector<BoneMesh>& bones,
                                   const std::string& muscle, int index);

}  // namespace reconsim
