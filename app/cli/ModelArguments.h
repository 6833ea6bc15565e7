// Command-line arguments shared by the commands that evaluate a model.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
// Coordinate values as users type them (degrees or metres) convert there.
#include "reconsim/model/Units.h"

namespace reconsim {

// What a command that takes a model reads from its command line: MODEL, --muscle-file
// and, where the command has one, --pose.
struct ModelOptions {
  std::string model_path;   // MODEL; empty: the shipped model
  std::string muscle_file;  // --muscle-file; empty: the one beside the joint file
  std::string pose;         // --pose, "knee_angle=-30,ankle_angle=10"
};

// The parts of the options' --help that depend on the command.
struct ModelOptionsHelp {
  std::string model =
      "a .jnt file (its .msl beside it) or a model folder; default: the shipped 1990 "
      "lower-limb model";
  // Which coordinates --pose sets, with an example; the units follow it. Empty: the
  // command takes no pose.
  std::string pose = "coordinate values, e.g. knee_angle=-30,ankle_angle=10";
};

// MODEL, --muscle-file and (unless help.pose is empty) --pose on `command`, read into
// `options`, which must live as long as the command.
void add_model_options(CLI::App* command, ModelOptions& options, const ModelOptionsHelp& help = {});

// The model the options name, the shipped one when MODEL is empty; the reader's
// warnings go to stderr. Throws what load_model throws.
LoadedModel load_model(const ModelOptions& options);

// A State of `model` at its default pose with --pose applied (see apply_pose).
State posed_state(const Model& model, const ModelOptions& options);

// "knee_angle=-30,ankle_angle=10" onto `state` (degrees for rotational coordinates).
// Throws std::invalid_argument naming the bad part (unknown coordinate, not a number,
// outside the coordinate's range).
void apply_pose(const Model& model, const std::string& pose, State& state);

// "SOL,MEDGAS" into muscle indices; throws std::invalid_argument for unknown names.
std::vector<int> parse_muscle_list(const Model& model, const std::string& list);

int require_coordinate(const Model& model, const std::string& name);
int require_group(const Model& model, const std::string& name);

}  // namespace reconsim
