// The render layer's cutter for osteotomies (surgery/BoneCutter.h): a segment's
// bones, read as the viewer finds them, cut by vtkClipClosedSurface (BoneCut.h).
// cut_segment_bones is a SegmentBoneCutter: the program passes it to the sessions
// and scripts it makes (SurgerySession, ScriptOptions::bone_cutter).
#pragma once

#include <optional>

#include "reconsim/surgery/BoneCutter.h"

namespace reconsim::render {

// The bones of the segment, its made bones (Model::made_bones) first, else the files
// found on the model's geometry search path from model.folder (GeometrySearch.h),
// cut by the plane. nullopt when a bone file is not found; std::invalid_argument
// naming the bone when it cannot be read or cut.
std::optional<SegmentBoneCut> cut_segment_bones(const Model& model, int segment,
                                                const Eigen::Vector3d& point,
                                                const Eigen::Vector3d& normal);

}  // namespace reconsim::render
