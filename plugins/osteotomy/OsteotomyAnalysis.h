// What an osteotomy would do, before it is applied: which joints, path points and
// wrap objects move with the fragment, and the muscles' lengths and a group's moment at the
// current pose on the model as it is and on a copy with the osteotomy applied,
// both evaluated by the engine. Plain C++ (no Qt), so the numbers the tool shows
// are the engine's.
#pragma once

#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim::osteotomy {

// What moves with the fragment (plan_osteotomy's decision, counted).
struct MovingSide {
  std::vector<std::string> joints;  // the attached joints carried by the fragment
  int path_points = 0;              // points of the cut segment on the moving side
  int muscles = 0;                  // muscles with at least one of those points
  std::vector<std::string> wrap_objects;  // of the cut segment, centred on the moving side
};

// Throws std::invalid_argument with the operation's message when it is invalid.
MovingSide moving_side(const Model& model, const Osteotomy& op);

struct MuscleLengthChange {
  int muscle = -1;
  double before = 0.0;  // muscle-tendon length, m
  double after = 0.0;
};

struct OsteotomyEffect {
  double moment_before = 0.0;  // the muscles' summed moment about the coordinate, N m
  double moment_after = 0.0;
  std::vector<MuscleLengthChange> lengths;  // one per muscle asked for, in order
};

// `current` is the model's evaluated pose (evaluate_pose); the copy with `op`
// applied is evaluated at the same coordinate values. Throws std::invalid_argument
// when the operation is invalid.
OsteotomyEffect osteotomy_effect(const Model& model, const State& current, const Osteotomy& op,
                                 const std::vector<int>& muscles, int coordinate);

}  // namespace reconsim::osteotomy
