// A model being operated on: the current model, the original as loaded, undo and
// redo to any depth, and the procedure so far as a Lua script.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/surgery/BoneCutter.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim {

class SurgerySession {
 public:
  // `bone_cutter` cuts the bones of the session's osteotomies (BoneCutter.h; the
  // program passes render::cut_segment_bones); without one they stay whole.
  explicit SurgerySession(Model original, SegmentBoneCutter bone_cutter = {});

  const Model& model() const { return current_; }
  const Model& original() const { return original_; }
  const SegmentBoneCutter& bone_cutter() const { return bone_cutter_; }

  // Validates and applies `op` (std::invalid_argument, model unchanged, on a bad
  // argument), records it for undo and in the procedure, and clears the redo list.
  void apply(const Operation& op);

  bool can_undo() const { return !done_.empty(); }
  bool can_redo() const { return !undone_.empty(); }
  // Restore the model exactly as it was before the last applied operation / apply
  // again the last undone one. std::logic_error when there is none.
  void undo();
  void redo();

  // The same three, keeping `state` (a State made for this session's model) fitting
  // the model. This is the one rule by which a State follows an edit, for a script's
  // model and a host's document alike:
  //  - re-planned (replan_kinematics) when the edit changed the topology: the
  //    segments and joints an osteotomy adds or its undo removes, or a restored
  //    joint, whose functions may depend on other coordinates (ModelPart::Kind
  //    Model and Kinematics); otherwise the plan still fits and is kept;
  //  - the pose kept, except each coordinate the edit set (SetCoordinate, its undo
  //    and redo) or whose recorded value (Coordinate::default_value) it changed:
  //    that one takes the recorded value, since a recorded pose undoes with the
  //    edit that recorded it;
  //  - the evaluation (lengths, forces, moment arms) is then stale: the caller runs
  //    evaluate_pose, which sizes it for the muscles the model has now.
  // An edit that fails (std::invalid_argument) changes neither.
  void apply(const Operation& op, State& state);
  void undo(State& state);
  void redo(State& state);

  // The applied operations (not those undone), in order: applying them to a fresh
  // session of the original model gives exactly the current model.
  std::vector<Operation> operations() const;

  // The same as a Lua script on the model object `m` (a header comment, then one
  // line per operation), which run on the original model reproduces this one.
  std::string procedure() const;

 private:
  // All joints and kinematic functions (ModelPart::Kind::Kinematics).
  struct Kinematics {
    std::vector<Joint> joints;
    std::vector<KinematicFunction> functions;
  };
  struct Done {
    Operation op;
    ModelPart part;
    // What the edit replaced.
    std::variant<Muscle, Joint, KinematicFunction, Coordinate, std::vector<Muscle>, Kinematics,
                 Model, WrapObject>
        before;
  };

  void restore(const Done& done);
  // Brings `state` to the model after an edit of `part`; `recorded_before` is
  // each coordinate's default value before it.
  void follow_edit(const ModelPart& part, const std::vector<double>& recorded_before,
                   State& state) const;

  Model original_;
  Model current_;
  SegmentBoneCutter bone_cutter_;
  std::vector<Done> done_;
  std::vector<Operation> undone_;  // the last undone at the back
};

}  // namespace reconsim
