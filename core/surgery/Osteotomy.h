// The osteotomy operation: which side of the cutting plane moves,
// and the joint of constants that holds the fragment's repositioning.
//
// Sides. Each joint attached to the cut segment has an origin in the segment's frame
// at the model's default pose: the child segment's origin, that is the joint's
// translation when the cut segment is the listed parent, and the segment's own origin
// when it is the listed child (both listings are handled alike). The joints that lead
// away from the model's root (those the kinematic walk takes from the cut segment)
// must all lie strictly on one side of the plane: that side is distal. With none (a
// leaf segment), distal is the side opposite the joint toward the root, which must
// then not lie on the distal side. Path points exactly on the plane stay. A wrap
// object moves with the side its centre (its frame's origin) lies on.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/surgery/BoneCutter.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim {

struct OsteotomyPlan {
  int segment = -1;         // the cut segment
  std::string new_segment;  // the names, defaults filled in
  std::string new_joint;
  // +1 when the side the normal points to moves, -1 when the other side does.
  double moving_side = 1.0;
  std::vector<int> moving_joints;  // attached joints whose origins are on the moving side
};

// Checks the operation against the model (std::invalid_argument with a message for
// the user) and decides what moves.
OsteotomyPlan plan_osteotomy(const Model& model, const Osteotomy& op);

// The joint from the cut segment (parent) to the fragment (child) giving
// x_segment = R (x_fragment - pivot) + pivot + translation: order t r1 r2 r3, the
// translation pivot - R pivot + translation, r1 = angle about the normalized axis.
Joint osteotomy_joint(const Osteotomy& op, const std::string& name, int segment, int fragment);

// Applies a planned osteotomy: appends the fragment and its joint, moves the
// joints, path points, markers and wrap objects of the moving side onto the
// fragment, and, when the operation asks for it and `bone_cutter` is given, shares
// the segment's bones cut by the plane between the two (without a cutter the bones
// stay whole on the fixed segment).
void apply_osteotomy(Model& model, const Osteotomy& op, const OsteotomyPlan& plan,
                     const SegmentBoneCutter& bone_cutter);

}  // namespace reconsim
