#include "reconsim/script/CoordinateDirection.h"

#include <stdexcept>

#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"

namespace reconsim {

namespace {

// The movements of the groups that group_direction knows (Appendix A's names).
struct GroupMovement {
  const char* group;
  const char* movement;
};
const GroupMovement kMovements[] = {
    {"hip_flex", "flexion"},
    {"hip_ext", "extension"},
    {"hip_add", "adduction"},
    {"hip_abd", "abduction"},
    {"hip_inrot", "internal rotation"},
    {"hip_extrot", "external rotation"},
    {"knee_ext", "extension"},
    {"knee_bend", "flexion"},
    {"ankle_df", "dorsiflexion"},
    {"ankle_pf", "plantarflexion"},
    {"inverter", "inversion"},
    {"everter", "eversion"},
};

std::string user_value(const Coordinate& c, double si) {
  return format_scaled(si, coordinate_units_per_si(c)) + " " + coordinate_unit(c);
}

// "flexion: knee_bend" for the groups of `model` acting on `coordinate` with `sign`.
std::string movement_toward(const Model& model, int coordinate, int sign) {
  std::string movement, groups;
  for (const MuscleGroup& g : model.groups) {
    int c = -1, s = 0;
    if (!group_direction(model, g.name, c, s) || c != coordinate || s != sign) continue;
    groups += (groups.empty() ? "" : ", ") + g.name;
    for (const GroupMovement& m : kMovements) {
      if (g.name == m.group && movement.empty()) movement = m.movement;
    }
  }
  if (groups.empty()) return "";
  return " (" + (movement.empty() ? groups : movement + ": " + groups) + ")";
}

}  // namespace

std::string coordinate_direction(const Model& model, int coordinate) {
  const Coordinate& c = model.coordinates.at(static_cast<std::size_t>(coordinate));
  return c.name + " runs from " + user_value(c, c.range_min) +
         movement_toward(model, coordinate, -1) + " to " + user_value(c, c.range_max) +
         movement_toward(model, coordinate, +1);
}

void require_increasing_range(const Model& model, int coordinate, double from, double to,
                              const std::string& what) {
  if (from < to) return;
  const Coordinate& c = model.coordinates.at(static_cast<std::size_t>(coordinate));
  const std::string range = "from " + user_value(c, from) + " to " + user_value(c, to);
  throw std::invalid_argument(what + ": the range " + range +
                              (from == to ? " is empty" : " runs backwards") +
                              "; give from < to: " + coordinate_direction(model, coordinate));
}

}  // namespace reconsim
