// Muscle quantities along a motion (section 7.3: "the lengths and velocities of each
// muscle-tendon complex, as determined from the joint angles and velocities, ...
// normalized by length at anatomical position"): for each frame the mapped coordinates are
// set from the motion (io/CoordinateMapping.h), the engine evaluates the muscles, and each
// muscle gives one curve over time. No VTK and no Qt, like PlotData.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/model/Sweep.h"

namespace reconsim {

struct MotionQuantity {
  enum class Kind {
    Engine,              // a quantity of the engine at each frame (Sweep.h's Quantity)
    LengthNormalized,    // muscle-tendon length / its length at the anatomical position
    Velocity,            // d(muscle-tendon length)/dt, m/s
    VelocityNormalized,  // that velocity / the length at the anatomical position, 1/s
  };
  Kind kind = Kind::Engine;
  Quantity engine = Quantity::MuscleTendonLength;  // for Kind::Engine

  bool operator==(const MotionQuantity& o) const {
    return kind == o.kind && (kind != Kind::Engine || engine == o.engine);
  }
};

// "muscle_tendon_length", "muscle_tendon_length_normalized", "muscle_tendon_velocity",
// "muscle_tendon_velocity_normalized", and every other name of parse_quantity
// ("fiber_length", "tendon_force", "moment_arm", ...). nullopt for an unknown name.
std::optional<MotionQuantity> parse_motion_quantity(const std::string& name);
std::string to_string(const MotionQuantity& q);    // the names above
std::vector<std::string> motion_quantity_names();  // "muscle_tendon_length" first
// The new name of a name that Lua API 0.5.0 renamed ("mt_length"), else "".
std::string renamed_motion_quantity(const std::string& name);
// "quantity 'mt_length' is now 'muscle_tendon_length'", or "unknown quantity 'x'
// (known: ...)": the error for a name parse_motion_quantity does not know.
std::string unknown_motion_quantity_message(const std::string& name);
std::string motion_quantity_unit(const MotionQuantity& q);  // "m", "m/s", "1/s", "" (ratio)

struct MotionSeriesSpec {
  MotionQuantity quantity;
  std::vector<std::string> muscles;  // one curve each; empty: every muscle of the model
  std::string moment_coordinate;     // for moment_arm, moment and active_moment
};

struct MotionSeries {
  std::string quantity;  // to_string(spec.quantity)
  std::string unit;
  std::vector<double> time;                 // seconds, the motion's frames
  std::vector<std::string> labels;          // the muscles
  std::vector<std::vector<double>> values;  // values[curve][frame], SI
  // The coordinates the motion drives, with their values at every frame in SI as the model
  // took them (after the mapping's sign, scale, offset and the model's clamping), and for
  // each how many frames were outside its range and clamped (for a warning).
  std::vector<std::string> coordinates;
  std::vector<std::vector<double>> coordinate_values;  // [coordinate][frame]
  std::vector<int> clamped_frames;
};

// `pose` holds the coordinates the motion does not drive. Lengths are normalized by the
// muscle-tendon length at the anatomical position: every coordinate at its default value
// (State(model); the 1990 model's defaults are all 0, the anatomical position of Appendix
// B). Velocities are analytic, dL/dt = sum over driven coordinates of dL/dq * dq/dt =
// -moment_arm * dq/dt, with dq/dt by second-order finite differences of the frames' values
// in time (three-point, for uneven steps too; one-sided at the ends). Throws
// std::invalid_argument for an unknown muscle or moment coordinate, a moment quantity
// without a moment coordinate, a motion without frames, or a pose made for another model.
MotionSeries compute_motion_series(const Model& model, const State& pose, const Motion& motion,
                                   const ResolvedMapping& mapping, const MotionSeriesSpec& spec);

// Comma-separated: "time (s)" then each label (quoted when needed), one row per frame;
// numbers in the shortest form that reads back bit-exactly.
std::string motion_series_csv(const MotionSeries& series);
// The series as a storage for write_sto: one column per curve, in SI (inDegrees=no).
Motion motion_series_to_motion(const MotionSeries& series);

}  // namespace reconsim
