#include "OsteotomyAnalysis.h"

#include "reconsim/model/Evaluation.h"
#include "reconsim/surgery/Osteotomy.h"

namespace reconsim::osteotomy {

MovingSide moving_side(const Model& model, const Osteotomy& op) {
  const OsteotomyPlan plan = plan_osteotomy(model, op);
  MovingSide side;
  for (int j : plan.moving_joints) side.joints.push_back(model.joints[j].name);
  // The same test apply_osteotomy makes: points on the plane stay.
  const Eigen::Vector3d normal = op.normal.normalized();
  for (const Muscle& muscle : model.muscles) {
    int moving = 0;
    for (const PathPoint& point : muscle.points) {
      if (point.segment == plan.segment &&
          normal.dot(point.position - op.point) * plan.moving_side > 0.0) {
        ++moving;
      }
    }
    side.path_points += moving;
    if (moving > 0) ++side.muscles;
  }
  for (const WrapObject& object : model.wrap_objects) {
    if (object.segment == plan.segment &&
        normal.dot(object.translation - op.point) * plan.moving_side > 0.0) {
      side.wrap_objects.push_back(object.name);
    }
  }
  return side;
}

OsteotomyEffect osteotomy_effect(const Model& model, const State& current, const Osteotomy& op,
                                 const std::vector<int>& muscles, int coordinate) {
  Model cut = model;
  // An Osteotomy does not look at the original; no bone cutter: the effect is the
  // muscles', and the tool's view cuts the bones it shows itself.
  apply_operation(cut, model, op);
  // The osteotomy adds a segment and a joint but no coordinate: the same pose.
  State after(cut);
  after.q = current.q;
  evaluate_pose(cut, after);

  OsteotomyEffect effect;
  if (coordinate >= 0 && coordinate < static_cast<int>(model.coordinates.size())) {
    effect.moment_before = total_moment(current, muscles, coordinate);
    effect.moment_after = total_moment(after, muscles, coordinate);
  }
  for (int m : muscles) {
    effect.lengths.push_back(MuscleLengthChange{m, current.muscles[m].muscle_tendon_length,
                                                after.muscles[m].muscle_tendon_length});
  }
  return effect;
}

}  // namespace reconsim::osteotomy
