// Curves of muscle quantities over a coordinate's range, two-coordinate grids, peaks,
// and the sensitivity of force to a parameter (sections 3.3, 4.6; Chapter 5).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim {

// What a sweep reports for each muscle (SI units: m, N, N m).
enum class Quantity {
  MuscleTendonLength,
  FiberLength,
  NormalizedFiberLength,  // lM / l0M
  TendonStretch,          // lT - lsT
  TendonStrain,           // (lT - lsT) / lsT
  TendonForce,            // active + passive, along the tendon
  ActiveForce,            // the part of the tendon force the active fibers carry
  PassiveForce,           // the part the passive fibers carry
  MomentArm,              // -dL/dq about the moment coordinate
  Moment,                 // tendon force x moment arm
  ActiveMoment,           // active force x moment arm
};
const char* to_string(Quantity q);                            // "moment_arm", ...
std::optional<Quantity> parse_quantity(const std::string& name);  // the same names
const std::vector<Quantity>& all_quantities();

// One muscle's value after evaluate_pose() or evaluate_muscles().
double quantity_value(const State& state, int muscle, Quantity q, int moment_coordinate);

struct SweepRequest {
  int coordinate = -1;  // the independent coordinate
  double from = 0.0;    // SI (radians or metres); from <= to
  double to = 0.0;
  double step = 0.0;  // > 0; the last point is `to` even when the range is not a multiple
  Quantity quantity = Quantity::Moment;
  std::vector<int> muscles;
  int moment_coordinate = -1;  // for moment arms and moments; -1: the swept coordinate
  bool sum = false;            // one summed curve instead of one curve per muscle
  int direction = 0;           // for summed moments: only members with this sign (+1, -1)
};

struct SweepResult {
  std::vector<double> x;                   // coordinate values, SI
  std::vector<std::vector<double>> curves;  // one per muscle, or one sum
};

// `pose` holds the values of the other coordinates. Throws std::invalid_argument
// for a bad request (unknown index, empty or reversed range, step <= 0, too many points).
SweepResult sweep(const Model& model, const State& pose, const SweepRequest& request);

struct GridResult {
  std::vector<double> x;       // values of the first coordinate
  std::vector<double> y;       // values of the second
  std::vector<double> values;  // values[i * y.size() + j] at (x[i], y[j]), summed over muscles
};
// A two-coordinate grid of the summed quantity: request.coordinate with from/to/step,
// and a second coordinate with its own range.
GridResult grid(const Model& model, const State& pose, const SweepRequest& request,
                int second_coordinate, double second_from, double second_to, double second_step);

struct Peak {
  double x = 0.0;
  double value = 0.0;
  std::size_t index = 0;
};
// The largest value of a curve and where it is (the first of equal maxima).
Peak peak_of(const std::vector<double>& x, const std::vector<double>& y);

// The change of a muscle's tendon slack length or optimal fiber length (metres)
// that lowers its force (tendon force, or its active part) at `pose` by `fraction`
// (0.05 for 5%): the change of smallest size, searched both ways up to +-50% of
// the parameter. nullopt when no change within that span lowers it so much.
std::optional<double> parameter_change_for_force_drop(const Model& model, const State& pose,
                                                      int muscle, MuscleParameter parameter,
                                                      double fraction,
                                                      ForcePart part = ForcePart::ActivePlusPassive);

}  // namespace reconsim
