#include "cli/ModelArguments.h"

#include <iostream>
#include <sstream>
#include <stdexcept>

#include "common/ResourcePaths.h"
#include "reconsim/io/TokenStream.h"
#include "reconsim/model/NameSuggestion.h"
#include "reconsim/model/Units.h"

namespace reconsim {

namespace {
std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}
}  // namespace

void add_model_options(CLI::App* command, ModelOptions& options, const ModelOptionsHelp& help) {
  command->add_option("MODEL", options.model_path, help.model);
  command->add_option("--muscle-file", options.muscle_file,
                      "the muscle file, if not beside the joint file");
  if (help.pose.empty()) return;
  // One text for the units, as apply_pose reads every --pose alike.
  command->add_option("--pose", options.pose,
                      help.pose +
                          " (degrees for rotational coordinates, metres for translational; "
                          "others at defaults)");
}

LoadedModel load_model(const ModelOptions& options) {
  LoadedModel loaded = load_model(
      options.model_path.empty() ? default_model_path() : options.model_path, options.muscle_file);
  for (const std::string& warning : loaded.warnings) std::cerr << warning << "\n";
  return loaded;
}

State posed_state(const Model& model, const ModelOptions& options) {
  State state(model);
  apply_pose(model, options.pose, state);
  return state;
}

int require_coordinate(const Model& model, const std::string& name) {
  const int index = model.find_coordinate(name);
  if (index < 0) {
    throw std::invalid_argument(unknown_name_message(model, ModelNameKind::Coordinate, name));
  }
  return index;
}

int require_group(const Model& model, const std::string& name) {
  const int index = model.find_group(name);
  if (index < 0) throw std::invalid_argument(unknown_name_message(model, ModelNameKind::Group, name));
  return index;
}

void apply_pose(const Model& model, const std::string& pose, State& state) {
  for (const std::string& part : split(pose, ',')) {
    const std::size_t equals = part.find('=');
    if (equals == std::string::npos) {
      throw std::invalid_argument("pose entry '" + part + "' is not NAME=VALUE");
    }
    const int c = require_coordinate(model, part.substr(0, equals));
    double value = 0;
    const std::string text = part.substr(equals + 1);
    if (!TokenStream::parse_number(text, value)) {
      throw std::invalid_argument("pose value '" + text + "' for " + part.substr(0, equals) +
                                  " is not a finite number");
    }
    const Coordinate& coordinate = model.coordinates[c];
    const double si = coordinate_from_user(coordinate, value);
    if (coordinate.clamped &&
        (si < coordinate.range_min - 1e-12 || si > coordinate.range_max + 1e-12)) {
      std::ostringstream message;
      message << coordinate.name << " = " << value << " " << coordinate_unit(coordinate)
              << " is outside its range [" << coordinate_to_user(coordinate, coordinate.range_min)
              << ", " << coordinate_to_user(coordinate, coordinate.range_max) << "]";
      throw std::invalid_argument(message.str());
    }
    state.q[c] = si;
  }
}

std::vector<int> parse_muscle_list(const Model& model, const std::string& list) {
  std::vector<int> muscles;
  for (const std::string& name : split(list, ',')) {
    const int m = model.find_muscle(name);
    if (m < 0) throw std::invalid_argument(unknown_name_message(model, ModelNameKind::Muscle, name));
    muscles.push_back(m);
  }
  if (muscles.empty()) throw std::invalid_argument("no muscles named");
  return muscles;
}

}  // namespace reconsim
