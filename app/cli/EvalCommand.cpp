#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/Commands.h"
#include "cli/ModelArguments.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"

namespace reconsim {

namespace {

using Json = nlohmann::ordered_json;

Json pose_json(const Model& model, const State& state) {
  Json pose;
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    pose[model.coordinates[c].name] = coordinate_to_user(model.coordinates[c], state.q[c]);
  }
  return pose;
}

Json evaluation_json(const Model& model, const State& state) {
  Json json;
  json["units"] = {{"length", "m"}, {"force", "N"}, {"moment", "N m"}, {"angle", "deg"}};
  json["pose"] = pose_json(model, state);
  json["muscles"] = Json::array();
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    const MuscleTendonEquilibrium& e = state.muscles[m];
    Json arms, moments;
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      arms[model.coordinates[c].name] = state.moment_arm(m, c);
      moments[model.coordinates[c].name] = muscle_moment(state, m, c);
    }
    json["muscles"].push_back({{"name", model.muscles[m].name},
                               {"muscle_tendon_length", e.muscle_tendon_length},
                               {"fiber_length", e.fiber_length},
                               {"normalized_fiber_length", e.normalized_fiber_length},
                               {"pennation_angle_deg", radians_to_degrees(e.pennation_angle)},
                               {"tendon_length", e.tendon_length},
                               {"tendon_stretch", e.tendon_stretch},
                               {"tendon_strain", e.tendon_strain},
                               {"tendon_force", e.tendon_force},
                               {"active_force", e.active_tendon_force()},
                               {"passive_force", e.passive_tendon_force()},
                               {"slack", e.slack},
                               {"moment_arms", arms},
                               {"moments", moments}});
  }
  return json;
}

void print_evaluation(const Model& model, const State& state, std::ostream& out) {
  out << "Pose:";
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    const Coordinate& coordinate = model.coordinates[c];
    out << " " << coordinate.name << "=" << coordinate_to_user(coordinate, state.q[c]) << " "
        << coordinate_unit(coordinate);
  }
  out << "\n\n" << std::left << std::setw(10) << "muscle" << std::right;
  for (const char* h :
       {"l_MT (m)", "l_M (m)", "l_M/l0M", "strain", "F_T (N)", "active (N)", "passive (N)"}) {
    out << std::setw(12) << h;
  }
  out << "  moments (N m)\n" << std::fixed;
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    const MuscleTendonEquilibrium& e = state.muscles[m];
    out << std::left << std::setw(10) << model.muscles[m].name << std::right << std::setprecision(4)
        << std::setw(12) << e.muscle_tendon_length << std::setw(12) << e.fiber_length
        << std::setw(12) << e.normalized_fiber_length << std::setw(12) << e.tendon_strain
        << std::setprecision(1) << std::setw(12) << e.tendon_force << std::setw(12)
        << e.active_tendon_force() << std::setw(12) << e.passive_tendon_force() << " ";
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      if (state.moment_arm(m, c) == 0.0) continue;  // coordinates the muscle does not span
      out << " " << model.coordinates[c].name << "=" << std::setprecision(2)
          << muscle_moment(state, m, c);
    }
    out << "\n";
  }
  out << std::defaultfloat;
}

}  // namespace

void add_eval_command(CLI::App& app, int& status) {
  auto* command =
      app.add_subcommand("eval",
                         "Every muscle's length, force, moment arms and moments at a pose "
                         "(full activation unless the model says otherwise)");
  auto model = std::make_shared<ModelOptions>();
  auto json = std::make_shared<bool>(false);
  add_model_options(command, *model);
  command->add_flag("--json", *json, "print JSON instead of text");
  command->callback([=, &status] {
    try {
      const LoadedModel loaded = load_model(*model);
      State state = posed_state(loaded.model, *model);
      evaluate_pose(loaded.model, state);
      if (*json) {
        std::cout << evaluation_json(loaded.model, state).dump(2) << "\n";
      } else {
        print_evaluation(loaded.model, state, std::cout);
      }
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

}  // namespace reconsim
