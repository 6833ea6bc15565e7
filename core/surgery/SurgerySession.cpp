#include "reconsim/surgery/SurgerySession.h"

#include <stdexcept>
#include <utility>

#include "reconsim/model/Kinematics.h"

namespace reconsim {

namespace {

// Each coordinate's recorded value: what a SetCoordinate changes.
std::vector<double> recorded_pose(const Model& model) {
  std::vector<double> values;
  values.reserve(model.coordinates.size());
  for (const Coordinate& c : model.coordinates) values.push_back(c.default_value);
  return values;
}

}  // namespace

SurgerySession::SurgerySession(Model original, SegmentBoneCutter bone_cutter)
    : original_(std::move(original)), current_(original_), bone_cutter_(std::move(bone_cutter)) {}

void SurgerySession::apply(const Operation& op) {
  validate(current_, original_, op);
  const ModelPart part = part_changed_by(current_, op);
  Done done{op, part, Muscle{}};
  switch (part.kind) {
    case ModelPart::Kind::Muscle: done.before = current_.muscles[part.index]; break;
    case ModelPart::Kind::Joint: done.before = current_.joints[part.index]; break;
    case ModelPart::Kind::Function: done.before = current_.functions[part.index]; break;
    case ModelPart::Kind::Coordinate: done.before = current_.coordinates[part.index]; break;
    case ModelPart::Kind::MuscleList: done.before = current_.muscles; break;
    case ModelPart::Kind::Kinematics:
      done.before = Kinematics{current_.joints, current_.functions};
      break;
    case ModelPart::Kind::Model: done.before = current_; break;
    case ModelPart::Kind::WrapObject: done.before = current_.wrap_objects[part.index]; break;
  }
  apply_operation(current_, original_, op, bone_cutter_);
  done_.push_back(std::move(done));
  undone_.clear();
}

void SurgerySession::restore(const Done& done) {
  switch (done.part.kind) {
    case ModelPart::Kind::Muscle:
      current_.muscles[done.part.index] = std::get<Muscle>(done.before);
      break;
    case ModelPart::Kind::Joint:
      current_.joints[done.part.index] = std::get<Joint>(done.before);
      break;
    case ModelPart::Kind::Function:
      current_.functions[done.part.index] = std::get<KinematicFunction>(done.before);
      break;
    case ModelPart::Kind::Coordinate:
      current_.coordinates[done.part.index] = std::get<Coordinate>(done.before);
      break;
    case ModelPart::Kind::MuscleList:
      current_.muscles = std::get<std::vector<Muscle>>(done.before);
      current_.rebuild_groups();
      break;
    case ModelPart::Kind::Kinematics: {
      const Kinematics& before = std::get<Kinematics>(done.before);
      current_.joints = before.joints;
      current_.functions = before.functions;
      break;
    }
    case ModelPart::Kind::Model:
      current_ = std::get<Model>(done.before);
      break;
    case ModelPart::Kind::WrapObject:
      current_.wrap_objects[done.part.index] = std::get<WrapObject>(done.before);
      break;
  }
}

void SurgerySession::undo() {
  if (done_.empty()) throw std::logic_error("nothing to undo");
  restore(done_.back());
  undone_.push_back(std::move(done_.back().op));
  done_.pop_back();
}

void SurgerySession::redo() {
  if (undone_.empty()) throw std::logic_error("nothing to redo");
  std::vector<Operation> rest = std::move(undone_);
  Operation op = std::move(rest.back());
  rest.pop_back();
  try {
    apply(op);  // clears undone_
  } catch (...) {
    rest.push_back(std::move(op));
    undone_ = std::move(rest);
    throw;
  }
  undone_ = std::move(rest);
}

void SurgerySession::follow_edit(const ModelPart& part, const std::vector<double>& recorded_before,
                                 State& state) const {
  if (part.kind == ModelPart::Kind::Model || part.kind == ModelPart::Kind::Kinematics) {
    replan_kinematics(current_, state);
  }
  const std::vector<Coordinate>& coordinates = current_.coordinates;
  for (std::size_t i = 0; i < coordinates.size() && i < state.q.size(); ++i) {
    const bool set_by_edit =
        part.kind == ModelPart::Kind::Coordinate && part.index == static_cast<int>(i);
    const bool recorded_changed =
        i >= recorded_before.size() || coordinates[i].default_value != recorded_before[i];
    if (set_by_edit || recorded_changed) state.q[i] = coordinates[i].default_value;
  }
}

void SurgerySession::apply(const Operation& op, State& state) {
  const std::vector<double> before = recorded_pose(current_);
  apply(op);
  follow_edit(done_.back().part, before, state);
}

void SurgerySession::undo(State& state) {
  if (done_.empty()) throw std::logic_error("nothing to undo");
  const std::vector<double> before = recorded_pose(current_);
  const ModelPart part = done_.back().part;
  undo();
  follow_edit(part, before, state);
}

void SurgerySession::redo(State& state) {
  const std::vector<double> before = recorded_pose(current_);
  redo();
  follow_edit(done_.back().part, before, state);
}

std::vector<Operation> SurgerySession::operations() const {
  std::vector<Operation> ops;
  ops.reserve(done_.size());
  for (const Done& d : done_) ops.push_back(d.op);
  return ops;
}

std::string SurgerySession::procedure() const {
  std::string name = original_.name;  // kept on the comment's line
  for (char& c : name) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::string text = "-- ReconSim procedure on model \"" + name + "\" (" +
                     std::to_string(done_.size()) + " operations)\n";
  for (const Done& d : done_) text += to_lua(current_, d.op) + "\n";
  return text;
}

}  // namespace reconsim
