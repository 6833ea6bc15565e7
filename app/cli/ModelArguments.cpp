#include "cli/ModelArguments.h"

#include <sstream>
#include <stdexcept>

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
