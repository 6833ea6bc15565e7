#include "reconsim/model/Evaluation.h"

#include <cstring>

#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"

namespace reconsim {

namespace {

void prepare(const Model& model, State& state) {
  const std::size_t n = model.muscles.size();
  if (state.muscles.size() != n) state.muscles.resize(n);
  if (state.moment_arms.size() != n * state.q.size()) state.moment_arms.resize(n * state.q.size());
  if (state.equilibrium_guesses.size() != n) state.equilibrium_guesses.resize(n);
}

void solve_muscle(const Model& model, int m, State& state) {
  const double length = length_and_moment_arms(
      model, m, state, &state.moment_arms[static_cast<std::size_t>(m) * state.q.size()]);
  if (model.muscles[m].tenotomized) {
    // A cut tendon carries nothing: no force, whatever the length.
    MuscleTendonEquilibrium cut;
    cut.muscle_tendon_length = length;
    cut.slack = true;
    state.muscles[m] = cut;
    return;
  }
  const MuscleTendonParameters parameters = MuscleTendonParameters::of(model, m);
  EquilibriumGuess& guess = state.equilibrium_guesses[m];
  if (!guess.built_for(parameters)) guess.reset(parameters);
  state.muscles[m] = solve_isometric(parameters, length, &guess);
}

}  // namespace

void evaluate_pose(const Model& model, State& state) {
  prepare(model, state);
  update_kinematics(model, state);
  update_velocities(model, state);
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) solve_muscle(model, m, state);
}

void evaluate_muscles(const Model& model, const std::vector<int>& muscles, State& state) {
  prepare(model, state);
  update_kinematics(model, state);
  update_velocities(model, state);
  for (int m : muscles) solve_muscle(model, m, state);
}

double muscle_moment(const State& state, int muscle, int coordinate, ForcePart part) {
  const MuscleTendonEquilibrium& e = state.muscles[muscle];
  double force = e.tendon_force;
  if (part == ForcePart::Active) force = e.active_tendon_force();
  if (part == ForcePart::Passive) force = e.passive_tendon_force();
  return force * state.moment_arm(muscle, coordinate);
}

double total_moment(const State& state, const std::vector<int>& muscles, int coordinate,
                    ForcePart part, int direction) {
  double sum = 0.0;
  for (int m : muscles) {
    // A member counts in the group's direction when its full moment has that sign.
    const double full = muscle_moment(state, m, coordinate);
    if (direction > 0 && !(full > 0)) continue;
    if (direction < 0 && !(full < 0)) continue;
    sum += part == ForcePart::ActivePlusPassive ? full : muscle_moment(state, m, coordinate, part);
  }
  return sum;
}

bool group_direction(const Model& model, const std::string& group, int& coordinate, int& sign) {
  struct Named {
    const char* group;
    const char* coordinate;
    int sign;
  };
  // Appendix A's group names with the sign conventions of Appendix B.
  static const Named kNamed[] = {
      {"hip_flex", "hip_flexion", +1},    {"hip_ext", "hip_flexion", -1},
      {"hip_add", "hip_adduction", +1},   {"hip_abd", "hip_adduction", -1},
      {"hip_inrot", "hip_rotation", +1},  {"hip_extrot", "hip_rotation", -1},
      {"knee_ext", "knee_angle", +1},     {"knee_bend", "knee_angle", -1},
      {"ankle_df", "ankle_angle", +1},    {"ankle_pf", "ankle_angle", -1},
      {"inverter", "subtalar_angle", +1}, {"everter", "subtalar_angle", -1},
  };
  for (const Named& n : kNamed) {
    if (group != n.group) continue;
    coordinate = model.find_coordinate(n.coordinate);
    sign = n.sign;
    return coordinate >= 0;
  }
  return false;
}

}  // namespace reconsim
