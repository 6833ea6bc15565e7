// How an osteotomy cuts the bone surfaces. Core has no mesh
// clipping: VTK's vtkClipClosedSurface does it (core/render/BoneCut.h), and the
// render layer registers a cutter here at start-up (render/OsteotomyBones.h), the
// way VTK's object factories register implementations. Without one (a program
// built without the render layer) an osteotomy moves the muscles and joints and
// leaves the bones whole on the fixed segment.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "reconsim/model/BoneMesh.h"
#include "reconsim/model/Model.h"

namespace reconsim {

// The bones of one segment cut by a plane, index for index with its bone_files:
// `below` the side the normal points away from, `above` the side it points to. A
// bone the plane misses is whole on its side and empty on the other.
struct SegmentBoneCut {
  std::vector<BoneMesh> below;
  std::vector<BoneMesh> above;
};

// Cuts `model.segments[segment]`'s bones (its made bones, else its files, found
// from model.folder) by the plane through `point` with `normal`, in the segment's
// frame. nullopt when the bones cannot be found (a model shown without surfaces);
// std::invalid_argument, with a message for the user, when a bone cannot be cut
// (an open surface).
using SegmentBoneCutter = std::function<std::optional<SegmentBoneCut>(
    const Model& model, int segment, const Eigen::Vector3d& point, const Eigen::Vector3d& normal)>;

// Set once at start-up, before any osteotomy (not synchronised).
void set_segment_bone_cutter(SegmentBoneCutter cutter);
const SegmentBoneCutter& segment_bone_cutter();

}  // namespace reconsim
