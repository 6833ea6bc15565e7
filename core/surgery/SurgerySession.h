// A model being operated on: the current model, the original as loaded,
// undo and redo to any depth, and the procedure so far as a Lua script.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim {

class SurgerySession {
 public:
  explicit SurgerySession(Model original);

  const Model& model() const { return current_; }
  const Model& original() const { return original_; }

  // Validates and applies `op` (std::invalid_argument, model unchanged, on a bad
  // argument), records it for undo and in the procedure, and clears the redo list.
  void apply(const Operation& op);

  bool can_undo() const { return !done_.empty(); }
  bool can_redo() const { return !undone_.empty(); }
  // Restore the model exactly as it was before the last applied operation / apply
  // again the last undone one. std::logic_error when there is none.
  void undo();
  void redo();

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
                 Model>
        before;
  };

  void restore(const Done& done);

  Model original_;
  Model current_;
  std::vector<Done> done_;
  std::vector<Operation> undone_;  // the last undone at the back
};

}  // namespace reconsim
