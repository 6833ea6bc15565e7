// Which motion column drives which model coordinate (section 7.3's animation sequences:
// a walk recorded for one model played through another). A user-editable text, one
// entry a line:
//
//   # OpenSim gait models -> the 1990 lower limb
//   hip_flexion_r  -> hip_flexion
//   mtp_angle_r    -> mtp_angle  scale -1   # the two models' toe axes point opposite ways
//   knee_angle_r   -> knee_angle offset 5   # offset in degrees (metres for translations)
//   pelvis_tx      -> ignore                 # never drive anything from this column
//   lumbar_bending -> lumbar_bending optional   # skipped when the motion lacks the column
//
// coordinate = scale * column + offset, with the column in SI: a column mapped onto a
// rotational coordinate of a motion in degrees is converted to radians first (only the
// model knows which columns are angles), and the offset is in the coordinate's file units
// (degrees or metres), like everything a user types. A column whose name is a coordinate
// of the model and that no entry names drives that coordinate as is (identity by name),
// unless an entry already drives the coordinate.
#pragma once

#include <string>
#include <vector>

#include "reconsim/io/MotionFile.h"
#include "reconsim/io/ParseError.h"
#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim {

struct CoordinateMapEntry {
  std::string column;
  std::string coordinate;  // empty: `ignore`
  double scale = 1.0;
  double offset = 0.0;    // the coordinate's file units: degrees (rotational) or metres
  bool optional = false;  // a motion without the column is not an error
  SourceLocation where;   // the entry's line, for errors found when it is applied

  bool ignored() const { return coordinate.empty(); }
};

struct CoordinateMapping {
  std::string name;  // the file it was read from, or "built-in ..."
  std::vector<CoordinateMapEntry> entries;
  bool identity_by_name = true;  // `identity off` turns the by-name rule off
};

// Parses the text above (`#` starts a remark; `identity off|on` on a line of its own).
// Throws ParseError (file:line:col) for a line without `->`, a column named twice, an
// unknown keyword, a scale or offset that is not a finite number, a scale of 0.
CoordinateMapping parse_coordinate_mapping(const std::string& text, const std::string& file_name);
CoordinateMapping read_coordinate_mapping(const std::string& path);
// Text that parses back into the same entries (numbers in the shortest exact form).
std::string format_coordinate_mapping(const CoordinateMapping& mapping);

// OpenSim's gait models (gait2392, gait2354, the walk subject01_walk1_ik.mot) onto the
// shipped 1990 lower limb: the right leg's seven coordinates. The pelvis, the left leg and
// the lumbar joint have no counterpart in the one-legged model with a fixed pelvis.
CoordinateMapping opensim_gait_to_lower_limb_1990();
// The same as the text a user starts editing from, with the reasons for each sign.
std::string opensim_gait_to_lower_limb_1990_text();

// The mapping a motion is played with when the user names none, one rule for every
// player (`reconsim motion`, `animate --motion`, rs.motion, the motion player): when some
// column is named like a coordinate of the model (a walk recorded for this model), identity
// by name; otherwise OpenSim's gait models onto the 1990 lower limb (the walk through the
// shipped model, whose coordinates have none of the walk's names).
bool motion_names_model_coordinates(const Model& model, const Motion& motion);
CoordinateMapping default_coordinate_mapping(const Model& model, const Motion& motion);
// The same as the text a user starts editing from: for identity by name, remarks only
// (no entries), saying how to add some; else opensim_gait_to_lower_limb_1990_text().
std::string default_coordinate_mapping_text(const Model& model, const Motion& motion);

// One column driving one coordinate, ready to apply: coordinate = scale * column_si +
// offset_si, column_si = value / file_units_per_si (as every reader converts degrees).
struct ResolvedMap {
  int column = -1;                 // index into Motion::names
  int coordinate = -1;             // index into Model::coordinates
  double file_units_per_si = 1.0;  // 1, or 180/pi for a motion in degrees onto an angle
  double scale = 1.0;
  double offset_si = 0.0;

  double unclamped(const Motion& motion, std::size_t frame) const;
};

struct ResolvedMapping {
  std::vector<ResolvedMap> maps;     // in the mapping's order, then identity-by-name columns
  std::vector<std::string> unused;   // motion columns that drive nothing (for a warning)
  std::vector<std::string> skipped;  // optional entries whose column the motion lacks
  std::vector<std::string> locked;   // entries onto locked coordinates: not driven
  // The value a column gives its coordinate at a frame, clamped to the coordinate's
  // range when the coordinate is clamped.
  double coordinate_value(const Model& model, const Motion& motion, const ResolvedMap& map,
                          std::size_t frame) const;
};

// Binds a mapping to a model and a motion. Throws ParseError at the entry's line for an
// entry whose column is not in the motion (unless optional) or whose coordinate is not in
// the model, and for two entries driving one coordinate; std::invalid_argument when
// nothing at all is driven.
ResolvedMapping resolve_mapping(const CoordinateMapping& mapping, const Model& model,
                                const Motion& motion);

// How many of the motion's frames drive each mapped coordinate out of its range (and are
// clamped there), in the order of mapping.maps. Counted once when a motion is bound, so
// that a player warns once, not on every frame.
std::vector<int> clamped_frame_counts(const Model& model, const Motion& motion,
                                      const ResolvedMapping& mapping);

// What a played motion warns of, as "warning: ..." lines: motion columns that drive nothing,
// optional entries skipped, entries onto locked coordinates.
std::vector<std::string> mapping_warnings(const ResolvedMapping& mapping,
                                          const std::string& motion_name);
// "warning: ..." lines for the coordinates a motion drove out of their range (clamped).
std::vector<std::string> clamping_warnings(const std::vector<std::string>& coordinates,
                                           const std::vector<int>& clamped_frames,
                                           std::size_t frame_count);
// The frame a player shows at `time`: the last frame at or before it, the first frame
// before the motion starts and the last after it ends (0 for a motion without frames).
std::size_t motion_frame_at(const Motion& motion, double time);

// Sets the driven coordinates of `state` to the motion's frame (the other coordinates
// keep their values). `state` must have been made for `model`.
void apply_motion_frame(const Model& model, const Motion& motion, const ResolvedMapping& mapping,
                        std::size_t frame, State& state);
// The same at any time, linearly between the frames around it (a player's scrubber), held
// at the first and last frames outside the motion.
void apply_motion_time(const Model& model, const Motion& motion, const ResolvedMapping& mapping,
                       double time, State& state);

}  // namespace reconsim
