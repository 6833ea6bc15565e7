#include "reconsim/io/CoordinateMapping.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Units.h"

namespace reconsim {

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

struct Word {
  std::string_view text;
  int column = 0;  // 1-based in the line
};

std::vector<Word> words_of(std::string_view line, std::size_t from) {
  std::vector<Word> words;
  std::size_t i = from;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t begin = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    words.push_back({line.substr(begin, i - begin), static_cast<int>(begin) + 1});
  }
  return words;
}

std::string quoted(std::string_view s) {
  return "'" + std::string(s) + "'";
}

double parse_number(const Word& word, const SourceLocation& line, const char* what) {
  std::string_view text = word.text;
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() ||
      !std::isfinite(value)) {
    throw ParseError(
        {line.file, line.line, word.column},
        std::string("expected a finite number for the ") + what + ", found " + quoted(word.text));
  }
  return value;
}

}  // namespace

CoordinateMapping parse_coordinate_mapping(const std::string& text, const std::string& file_name) {
  const FileName file(file_name);
  CoordinateMapping mapping;
  mapping.name = file_name;
  std::map<std::string, int> column_lines;
  std::string_view rest = text;
  int number = 0;
  while (!rest.empty()) {
    ++number;
    std::size_t end = 0;
    while (end < rest.size() && rest[end] != '\n' && rest[end] != '\r') ++end;
    std::string_view line = rest.substr(0, end);
    if (end < rest.size() && rest[end] == '\r' && end + 1 < rest.size() && rest[end + 1] == '\n') {
      ++end;
    }
    rest.remove_prefix(std::min(end + 1, rest.size()));
    const std::size_t remark = line.find('#');
    if (remark != std::string_view::npos) line = line.substr(0, remark);
    if (trim(line).empty()) continue;
    const SourceLocation at{file, number, 0};

    const std::size_t arrow = line.find("->");
    if (arrow == std::string_view::npos) {
      const std::vector<Word> words = words_of(line, 0);
      if (words[0].text == "identity") {
        if (words.size() == 2 && (words[1].text == "on" || words[1].text == "off")) {
          mapping.identity_by_name = words[1].text == "on";
          continue;
        }
        throw ParseError({file, number, words[0].column},
                         "expected 'identity on' or 'identity off'");
      }
      throw ParseError(
          {file, number, words[0].column},
          "expected 'COLUMN -> COORDINATE' (or 'identity on|off'), found " + quoted(trim(line)));
    }
    CoordinateMapEntry entry;
    const std::string_view column = trim(line.substr(0, arrow));
    std::size_t column_start = 0;
    while (column_start < line.size() && is_blank(line[column_start])) ++column_start;
    entry.where = {file, number, static_cast<int>(column_start) + 1};
    if (column.empty()) {
      throw ParseError({file, number, static_cast<int>(arrow) + 1}, "no motion column before '->'");
    }
    entry.column = std::string(column);
    const std::vector<Word> words = words_of(line, arrow + 2);
    if (words.empty()) {
      throw ParseError({file, number, static_cast<int>(line.size()) + 1},
                       "no coordinate after '->' (write 'ignore' to leave the column unused)");
    }
    if (words[0].text != "ignore") entry.coordinate = std::string(words[0].text);
    bool scaled = false, offset = false;
    for (std::size_t w = 1; w < words.size(); ++w) {
      const Word& word = words[w];
      if (word.text == "optional") {
        entry.optional = true;
        continue;
      }
      if (word.text != "scale" && word.text != "offset") {
        throw ParseError({file, number, word.column},
                         "unknown word " + quoted(word.text) +
                             ": expected scale NUMBER, offset NUMBER or optional");
      }
      if (entry.ignored()) {
        throw ParseError({file, number, word.column},
                         "an ignored column takes no " + std::string(word.text));
      }
      if (w + 1 == words.size()) {
        throw ParseError({file, number, static_cast<int>(line.size()) + 1},
                         "expected a number after " + quoted(word.text));
      }
      const Word& value = words[++w];
      if (word.text == "scale") {
        if (scaled) throw ParseError({file, number, word.column}, "the scale is given twice");
        scaled = true;
        entry.scale = parse_number(value, at, "scale");
        if (entry.scale == 0.0) {
          throw ParseError({file, number, value.column},
                           "a scale of 0 drives nothing (map the column to 'ignore' instead)");
        }
      } else {
        if (offset) throw ParseError({file, number, word.column}, "the offset is given twice");
        offset = true;
        entry.offset = parse_number(value, at, "offset");
      }
    }
    const auto [previous, inserted] = column_lines.emplace(entry.column, number);
    if (!inserted) {
      throw ParseError(entry.where, "column " + quoted(entry.column) +
                                        " is already mapped on line " +
                                        std::to_string(previous->second));
    }
    mapping.entries.push_back(std::move(entry));
  }
  return mapping;
}

CoordinateMapping read_coordinate_mapping(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError({path, 0, 0}, "cannot open the coordinate mapping");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_coordinate_mapping(text.str(), path);
}

std::string format_coordinate_mapping(const CoordinateMapping& mapping) {
  std::string out;
  if (!mapping.identity_by_name) out += "identity off\n";
  for (const CoordinateMapEntry& e : mapping.entries) {
    out += e.column + " -> " + (e.ignored() ? std::string("ignore") : e.coordinate);
    if (e.scale != 1.0) out += " scale " + format_number(e.scale);
    if (e.offset != 0.0) out += " offset " + format_number(e.offset);
    if (e.optional) out += " optional";
    out += "\n";
  }
  return out;
}

// Both models descend from this dissertation's lower limb: gait2392's right leg has the
// same joint axes, the same rotation order at the hip (flexion about z, adduction about x,
// rotation about y) and the same knee and ankle kinematics, so the signs agree wherever the
// axes do. Appendix B's signs (the .jnt's header): hip flexion, adduction and internal
// rotation positive; knee angle 0 at full extension and negative in flexion (range -90 to
// 0), which is OpenSim's knee_angle_r too (range -120 to 10; the walk's knee runs from
// about +1 to -70 degrees); ankle dorsiflexion positive. Only the toe axis differs:
// gait2392 turns mtp_angle_r about (-0.581, 0, 0.814), pointing laterally, so positive
// lifts the toes (extension); the 1990 toe joint turns about (0.581, 0, -0.814), so
// positive bends them down (flexion); hence scale -1.
std::string opensim_gait_to_lower_limb_1990_text() {
  return R"(# OpenSim gait models (gait2392, gait2354, their walks) -> the 1990 lower limb.
# coordinate = scale * column + offset (offset in degrees). The 1990 model is a right leg
# with a fixed pelvis: the pelvis, left-leg and lumbar columns drive nothing.
# Same axes and signs (Appendix B: hip flexion, adduction and internal rotation positive):
hip_flexion_r -> hip_flexion
hip_adduction_r -> hip_adduction
hip_rotation_r -> hip_rotation
# Both 0 at full extension and negative in flexion (1990: -90..0; OpenSim: -120..10):
knee_angle_r -> knee_angle
# Both dorsiflexion positive about the same ankle axis (-0.105, -0.174, 0.979):
ankle_angle_r -> ankle_angle
# The same subtalar axis (Inman): inversion positive in both:
subtalar_angle_r -> subtalar_angle
# Opposite toe axes: OpenSim (-0.581, 0, 0.814), positive = toes up (extension);
# 1990 (0.581, 0, -0.814), positive = toes down (flexion):
mtp_angle_r -> mtp_angle scale -1
)";
}

CoordinateMapping opensim_gait_to_lower_limb_1990() {
  CoordinateMapping mapping = parse_coordinate_mapping(opensim_gait_to_lower_limb_1990_text(),
                                                       "built-in opensim_gait_to_lower_limb_1990");
  return mapping;
}

double ResolvedMap::unclamped(const Motion& motion, std::size_t frame) const {
  return scale * from_file_units(motion.rows[frame][column], file_units_per_si) + offset_si;
}

double ResolvedMapping::coordinate_value(const Model& model, const Motion& motion,
                                         const ResolvedMap& map, std::size_t frame) const {
  return model.coordinates[map.coordinate].clamp(map.unclamped(motion, frame));
}

ResolvedMapping resolve_mapping(const CoordinateMapping& mapping, const Model& model,
                                const Motion& motion) {
  ResolvedMapping resolved;
  std::vector<int> driven_by(model.coordinates.size(), -1);  // the entry's line, or 0: by name
  std::vector<bool> named(motion.names.size(), false);
  auto add = [&](int column, int coordinate, double scale, double offset_file_units) {
    const bool rotational = model.coordinates[coordinate].kind == CoordinateKind::Rotational;
    ResolvedMap map;
    map.column = column;
    map.coordinate = coordinate;
    map.file_units_per_si = rotational && motion.in_degrees ? kDegreesPerRadian : 1.0;
    map.scale = scale;
    map.offset_si =
        rotational ? from_file_units(offset_file_units, kDegreesPerRadian) : offset_file_units;
    resolved.maps.push_back(map);
  };
  for (const CoordinateMapEntry& e : mapping.entries) {
    const int column = motion.find_column(e.column);
    if (column < 0) {
      if (e.optional) {
        resolved.skipped.push_back(e.column);
        continue;
      }
      throw ParseError(e.where, "the motion has no column '" + e.column +
                                    "' (mark the entry optional if it may be absent)");
    }
    named[column] = true;
    if (e.ignored()) continue;
    const int coordinate = model.find_coordinate(e.coordinate);
    if (coordinate < 0) {
      throw ParseError(e.where,
                       "the model '" + model.name + "' has no coordinate '" + e.coordinate + "'");
    }
    if (driven_by[coordinate] >= 0) {
      throw ParseError(e.where, "coordinate '" + e.coordinate + "' is already driven (line " +
                                    std::to_string(driven_by[coordinate]) + ")");
    }
    driven_by[coordinate] = e.where.line;
    if (model.coordinates[coordinate].locked) {
      resolved.locked.push_back(e.column);
      continue;
    }
    add(column, coordinate, e.scale, e.offset);
  }
  for (std::size_t c = 0; c < motion.names.size(); ++c) {
    if (named[c]) continue;
    const int coordinate = mapping.identity_by_name ? model.find_coordinate(motion.names[c]) : -1;
    if (coordinate < 0 || driven_by[coordinate] >= 0) {
      resolved.unused.push_back(motion.names[c]);
      continue;
    }
    driven_by[coordinate] = 0;
    if (model.coordinates[coordinate].locked) {
      resolved.locked.push_back(motion.names[c]);
      continue;
    }
    add(static_cast<int>(c), coordinate, 1.0, 0.0);
  }
  if (resolved.maps.empty()) {
    throw std::invalid_argument("the mapping '" + mapping.name +
                                "' drives no coordinate of the model '" + model.name +
                                "' from this motion");
  }
  return resolved;
}

bool motion_names_model_coordinates(const Model& model, const Motion& motion) {
  return std::any_of(motion.names.begin(), motion.names.end(),
                     [&](const std::string& column) { return model.find_coordinate(column) >= 0; });
}

CoordinateMapping default_coordinate_mapping(const Model& model, const Motion& motion) {
  if (!motion_names_model_coordinates(model, motion)) return opensim_gait_to_lower_limb_1990();
  CoordinateMapping identity;  // no entries: every column named like a coordinate drives it
  identity.name = "identity by name";
  return identity;
}

std::string default_coordinate_mapping_text(const Model& model, const Motion& motion) {
  if (!motion_names_model_coordinates(model, motion)) return opensim_gait_to_lower_limb_1990_text();
  return "# The motion's columns are named like the model's coordinates: each drives its\n"
         "# coordinate as is (identity by name). Add 'COLUMN -> COORDINATE [scale S] [offset D]'\n"
         "# lines to map other columns, 'COLUMN -> ignore' to leave one out.\n";
}

std::vector<int> clamped_frame_counts(const Model& model, const Motion& motion,
                                      const ResolvedMapping& mapping) {
  std::vector<int> counts(mapping.maps.size(), 0);
  for (std::size_t k = 0; k < mapping.maps.size(); ++k) {
    const ResolvedMap& map = mapping.maps[k];
    for (std::size_t f = 0; f < motion.frame_count(); ++f) {
      if (mapping.coordinate_value(model, motion, map, f) != map.unclamped(motion, f)) {
        ++counts[k];
      }
    }
  }
  return counts;
}

std::vector<std::string> mapping_warnings(const ResolvedMapping& mapping,
                                          const std::string& motion_name) {
  std::vector<std::string> warnings;
  auto joined = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
    return text;
  };
  if (!mapping.unused.empty()) {
    warnings.push_back(motion_name + ": warning: " + std::to_string(mapping.unused.size()) +
                       " column(s) drive nothing in the model: " + joined(mapping.unused));
  }
  if (!mapping.skipped.empty()) {
    warnings.push_back(motion_name + ": warning: optional mapping entries without a column: " +
                       joined(mapping.skipped));
  }
  if (!mapping.locked.empty()) {
    warnings.push_back(motion_name + ": warning: mapped onto locked coordinates, not driven: " +
                       joined(mapping.locked));
  }
  return warnings;
}

std::vector<std::string> clamping_warnings(const std::vector<std::string>& coordinates,
                                           const std::vector<int>& clamped_frames,
                                           std::size_t frame_count) {
  std::vector<std::string> warnings;
  for (std::size_t k = 0; k < coordinates.size() && k < clamped_frames.size(); ++k) {
    if (clamped_frames[k] == 0) continue;
    warnings.push_back("warning: " + coordinates[k] + " is outside its range in " +
                       std::to_string(clamped_frames[k]) + " of " + std::to_string(frame_count) +
                       " frames; clamped to the range there");
  }
  return warnings;
}

std::size_t motion_frame_at(const Motion& motion, double time) {
  const auto after = std::upper_bound(motion.time.begin(), motion.time.end(), time);
  return after == motion.time.begin() ? 0
                                      : static_cast<std::size_t>(after - motion.time.begin()) - 1;
}

void apply_motion_frame(const Model& model, const Motion& motion, const ResolvedMapping& mapping,
                        std::size_t frame, State& state) {
  if (frame >= motion.frame_count()) throw std::out_of_range("no such motion frame");
  for (const ResolvedMap& map : mapping.maps) {
    state.q[map.coordinate] = mapping.coordinate_value(model, motion, map, frame);
  }
}

void apply_motion_time(const Model& model, const Motion& motion, const ResolvedMapping& mapping,
                       double time, State& state) {
  const std::size_t n = motion.frame_count();
  if (n == 0) throw std::out_of_range("the motion has no frames");
  if (!(time > motion.time.front())) return apply_motion_frame(model, motion, mapping, 0, state);
  if (!(time < motion.time.back())) return apply_motion_frame(model, motion, mapping, n - 1, state);
  const std::size_t after = static_cast<std::size_t>(
      std::upper_bound(motion.time.begin(), motion.time.end(), time) - motion.time.begin());
  const std::size_t before = after - 1;
  const double w = (time - motion.time[before]) / (motion.time[after] - motion.time[before]);
  for (const ResolvedMap& map : mapping.maps) {
    // Interpolated before clamping, as the player would show the recorded motion.
    const double a = map.unclamped(motion, before);
    const double b = map.unclamped(motion, after);
    state.q[map.coordinate] = model.coordinates[map.coordinate].clamp(a + w * (b - a));
  }
}

}  // namespace reconsim
