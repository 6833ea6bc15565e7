// Command-line arguments shared by the commands that evaluate a model.
#pragma once

#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
// Coordinate values as users type them (degrees or metres) convert there.
#include "reconsim/model/Units.h"

namespace reconsim {

// "knee_angle=-30,ankle_angle=10" onto `state` (degrees for rotational coordinates).
// Throws std::invalid_argument naming the bad part (unknown coordinate, not a number,
// outside the coordinate's range).
void apply_pose(const Model& model, const std::string& pose, State& state);

// "SOL,MEDGAS" into muscle indices; throws std::invalid_argument for unknown names.
std::vector<int> parse_muscle_list(const Model& model, const std::string& list);

int require_coordinate(const Model& model, const std::string& name);
int require_group(const Model& model, const std::string& name);

}  // namespace reconsim
