#include "reconsim/model/Model.h"

#include <algorithm>

namespace reconsim {

namespace {
template <class T>
int find_by_name(const std::vector<T>& items, const std::string& name) {
  auto it = std::find_if(items.begin(), items.end(),
                         [&](const T& item) { return item.name == name; });
  return it == items.end() ? -1 : static_cast<int>(it - items.begin());
}
}  // namespace

const char* dof_name(int dof) {
  static const char* const names[kDofCount] = {"tx", "ty", "tz", "r1", "r2", "r3"};
  return dof >= 0 && dof < kDofCount ? names[dof] : "?";
}

const char* to_string(JointStep step) {
  switch (step) {
    case JointStep::Translation: return "t";
    case JointStep::Rotation1: return "r1";
    case JointStep::Rotation2: return "r2";
    case JointStep::Rotation3: return "r3";
  }
  return "?";
}

const char* to_string(MuscleParameter p) {
  switch (p) {
    case MuscleParameter::MaxForce: return "max_force";
    case MuscleParameter::OptimalFiberLength: return "optimal_fiber_length";
    case MuscleParameter::TendonSlackLength: return "tendon_slack_length";
    case MuscleParameter::PennationAngle: return "pennation_angle";
    case MuscleParameter::Activation: return "activation";
    case MuscleParameter::MaxContractionVelocity: return "max_contraction_velocity";
  }
  return "?";
}

const char* to_string(MuscleCurve c) {
  switch (c) {
    case MuscleCurve::TendonForceLength: return "tendon_force_length";
    case MuscleCurve::ActiveForceLength: return "active_force_length";
    case MuscleCurve::PassiveForceLength: return "passive_force_length";
    case MuscleCurve::ForceVelocity: return "force_velocity";
  }
  return "?";
}

int Model::find_segment(const std::string& n) const { return find_by_name(segments, n); }
int Model::find_coordinate(const std::string& n) const { return find_by_name(coordinates, n); }
int Model::find_joint(const std::string& n) const { return find_by_name(joints, n); }
int Model::find_function(const std::string& n) const { return find_by_name(functions, n); }
int Model::find_muscle(const std::string& n) const { return find_by_name(muscles, n); }
int Model::find_group(const std::string& n) const { return find_by_name(groups, n); }
int Model::find_wrap_object(const std::string& n) const { return find_by_name(wrap_objects, n); }

double Model::builtin_parameter(MuscleParameter p) {
  switch (p) {
    case MuscleParameter::Activation: return 1.0;
    case MuscleParameter::MaxContractionVelocity: return 10.0;
    default: return 0.0;
  }
}

double Model::parameter(int muscle, MuscleParameter p) const {
  if (const auto& own = muscles.at(muscle).parameter(p)) return *own;
  if (default_muscle) {
    if (const auto& inherited = default_muscle->parameter(p)) return *inherited;
  }
  return builtin_parameter(p);
}

const ScalarFunction* Model::curve(int muscle, MuscleCurve c) const {
  if (const auto& own = muscles.at(muscle).curve(c)) return &*own;
  if (default_muscle) {
    if (const auto& inherited = default_muscle->curve(c)) return &*inherited;
  }
  return nullptr;
}

void Model::rebuild_groups() {
  groups.clear();
  for (int m = 0; m < static_cast<int>(muscles.size()); ++m) {
    for (const std::string& group_name : muscles[m].groups) {
      int g = find_group(group_name);
      if (g < 0) {
        groups.push_back({group_name, {}});
        g = static_cast<int>(groups.size()) - 1;
      }
      // Muscles come in order, so a muscle naming a group twice is the last member.
      auto& members = groups[g].muscles;
      if (members.empty() || members.back() != m) members.push_back(m);
    }
  }
}

}  // namespace reconsim
