// The plot maker's curves (section 3.3, Figure 4.23): each value is the engine's
// (sweep() and evaluate_pose() at the same pose, bit for bit), groups sum their
// members as sweep() does, snapshots survive an edit of the model, bad specs are
// refused with a clear message, and the CSV reads back exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/ShippedModel.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Sweep.h"
#include "reconsim/model/Units.h"
#include "reconsim/plot/PlotData.h"

namespace reconsim {
namespace {

using test::coordinate;
using test::lower_limb;
using test::muscle;

State test_pose(const Model& model) {
  State pose(model);
  pose.q[coordinate("hip_flexion")] = degrees_to_radians(25);
  pose.q[coordinate("knee_angle")] = degrees_to_radians(-30);
  pose.q[coordinate("ankle_angle")] = degrees_to_radians(10);
  pose.q[coordinate("subtalar_angle")] = degrees_to_radians(-4);
  return pose;
}

PlotSpec knee_spec(Quantity quantity) {
  PlotSpec spec;
  spec.quantity = quantity;
  spec.coordinate = "knee_angle";
  spec.from = degrees_to_radians(-90);
  spec.to = degrees_to_radians(5);
  spec.points = 39;
  spec.muscles = {"RF", "VASLAT", "BIFEMLH", "MEDGAS", "SOL"};
  return spec;
}

// The sweep() request with the same points: step (to - from) / (points - 1).
SweepRequest request_for(const PlotSpec& spec, std::vector<int> muscles) {
  SweepRequest r;
  r.coordinate = coordinate(spec.coordinate.c_str());
  r.from = spec.from;
  r.to = spec.to;
  r.step = (spec.to - spec.from) / (spec.points - 1);
  r.quantity = spec.quantity;
  r.muscles = std::move(muscles);
  if (!spec.moment_coordinate.empty()) {
    r.moment_coordinate = coordinate(spec.moment_coordinate.c_str());
  }
  return r;
}

std::vector<int> indices(const std::vector<std::string>& names) {
  std::vector<int> result;
  for (const std::string& n : names) result.push_back(muscle(n.c_str()));
  return result;
}

TEST(PlotData, EveryQuantityEqualsTheSweepBitForBit) {
  const Model& model = lower_limb();
  const State pose = test_pose(model);
  for (Quantity q : all_quantities()) {
    SCOPED_TRACE(to_string(q));
    PlotSpec spec = knee_spec(q);
    if (q == Quantity::MomentArm) spec.moment_coordinate = "hip_flexion";  // a biarticular view
    const PlotData data = compute_plot(model, pose, spec);
    const SweepResult expected = sweep(model, pose, request_for(spec, indices(spec.muscles)));
    ASSERT_EQ(data.curves.size(), spec.muscles.size());
    ASSERT_EQ(expected.x.size(), static_cast<std::size_t>(spec.points));
    for (std::size_t c = 0; c < data.curves.size(); ++c) {
      EXPECT_EQ(data.curves[c].label, spec.muscles[c]);
      EXPECT_FALSE(data.curves[c].snapshot);
      ASSERT_EQ(data.curves[c].y.size(), expected.x.size());
      for (std::size_t i = 0; i < expected.x.size(); ++i) {
        EXPECT_EQ(data.curves[c].y[i], expected.curves[c][i]) << "point " << i;
        // Degrees, as short as they can be while naming the same point.
        EXPECT_NEAR(data.curves[c].x[i], radians_to_degrees(expected.x[i]), 1e-12);
      }
    }
  }
}

TEST(PlotData, ValuesEqualEvaluatePoseAtTheSamePose) {
  const Model& model = lower_limb();
  const State pose = test_pose(model);
  const PlotSpec spec = knee_spec(Quantity::TendonForce);
  const PlotData data = compute_plot(model, pose, spec);
  const double step = (spec.to - spec.from) / (spec.points - 1);
  auto evaluated_at = [&](int i) {
    State state = pose;
    state.q[coordinate("knee_angle")] = i == spec.points - 1 ? spec.to : spec.from + i * step;
    evaluate_pose(model, state);
    return state;
  };
  const State first = evaluated_at(0);
  for (int i : {0, 7, 19, spec.points - 1}) {
    const State state = evaluated_at(i);
    for (std::size_t c = 0; c < spec.muscles.size(); ++c) {
      const int m = muscle(spec.muscles[c].c_str());
      const double value = data.curves[c].y[i];
      if (muscle_depends_on(model, m, coordinate("knee_angle"), pose)) {
        EXPECT_EQ(value, state.muscles[m].tendon_force) << spec.muscles[c] << " point " << i;
      } else {
        // As in sweep(), a muscle the knee does not move is solved once, at the
        // first point; elsewhere its length differs only by rounding.
        EXPECT_EQ(value, first.muscles[m].tendon_force) << spec.muscles[c] << " point " << i;
        EXPECT_NEAR(value, state.muscles[m].tendon_force, 1e-9 * std::abs(value));
      }
    }
  }
  // SOL does not cross the knee; the others here do.
  EXPECT_FALSE(muscle_depends_on(model, muscle("SOL"), coordinate("knee_angle"), pose));
  EXPECT_TRUE(muscle_depends_on(model, muscle("MEDGAS"), coordinate("knee_angle"), pose));
  // The ends are the range's ends, in degrees.
  EXPECT_EQ(data.curves[0].x.front(), -90.0);
  EXPECT_EQ(data.curves[0].x.back(), 5.0);
  EXPECT_NEAR(data.curves[0].x[1], -90.0 + 95.0 / 38, 1e-12);
}

TEST(PlotData, LabelsCarryUnits) {
  const Model& model = lower_limb();
  const State pose(model);
  PlotSpec spec = knee_spec(Quantity::Moment);
  PlotData data = compute_plot(model, pose, spec);
  EXPECT_EQ(data.x_label, "knee_angle (deg)");
  EXPECT_EQ(data.y_label, "moment (N m)");
  EXPECT_NE(data.title.find("knee_angle"), std::string::npos);
  spec.quantity = Quantity::MomentArm;
  EXPECT_EQ(compute_plot(model, pose, spec).y_label, "moment arm (m)");
  spec.quantity = Quantity::TendonForce;
  EXPECT_EQ(compute_plot(model, pose, spec).y_label, "tendon force (N)");
  spec.quantity = Quantity::NormalizedFiberLength;
  EXPECT_EQ(compute_plot(model, pose, spec).y_label, "normalized fiber length");
}

TEST(PlotData, TranslationalCoordinateIsShownInMetres) {
  // The shipped model has no translational coordinate: call the knee one (the
  // engine reads the value the same way; only the display unit changes).
  Model model = lower_limb();
  model.coordinates[coordinate("knee_angle")].kind = CoordinateKind::Translational;
  PlotSpec spec = knee_spec(Quantity::MuscleTendonLength);
  spec.from = -0.5;
  spec.to = 0.25;
  const PlotData data = compute_plot(model, State(model), spec);
  EXPECT_EQ(data.x_label, "knee_angle (m)");
  EXPECT_EQ(data.curves[0].x.front(), -0.5);
  EXPECT_EQ(data.curves[0].x.back(), 0.25);
  EXPECT_EQ(data.curves[0].x[1], -0.5 + 0.75 / (spec.points - 1));
}

TEST(PlotData, GroupMomentSumsTheMembersInItsDirectionAsSweepDoes) {
  const Model& model = lower_limb();
  const State pose = test_pose(model);
  PlotSpec spec = knee_spec(Quantity::Moment);
  spec.coordinate = "hip_flexion";
  spec.from = degrees_to_radians(-20);
  spec.to = degrees_to_radians(80);
  spec.muscles.clear();
  spec.groups = {"hip_ext", "hip_flex"};
  const PlotData data = compute_plot(model, pose, spec);
  ASSERT_EQ(data.curves.size(), 2u);
  EXPECT_EQ(data.curves[0].label, "hip_ext");
  for (std::size_t g = 0; g < 2; ++g) {
    SweepRequest r = request_for(spec, test::group(spec.groups[g].c_str()));
    r.sum = true;
    r.direction = g == 0 ? -1 : +1;  // hip_ext extends (negative), hip_flex flexes
    const SweepResult expected = sweep(model, pose, r);
    for (std::size_t i = 0; i < expected.x.size(); ++i) {
      EXPECT_EQ(data.curves[g].y[i], expected.curves[0][i]) << spec.groups[g] << " point " << i;
    }
  }
  // The extensors' curve is an extension moment throughout.
  for (double y : data.curves[0].y) EXPECT_LE(y, 0.0);

  // Members: one curve per member, each equal to that muscle alone.
  spec.group_members = true;
  spec.groups = {"hip_ext"};
  const PlotData members = compute_plot(model, pose, spec);
  const std::vector<int>& group = test::group("hip_ext");
  ASSERT_EQ(members.curves.size(), group.size());
  PlotSpec alone = spec;
  alone.groups.clear();
  alone.group_members = false;
  for (std::size_t k = 0; k < group.size(); ++k) {
    EXPECT_EQ(members.curves[k].label, model.muscles[group[k]].name);
    alone.muscles = {model.muscles[group[k]].name};
    EXPECT_EQ(members.curves[k].y, compute_plot(model, pose, alone).curves[0].y);
  }
}

TEST(PlotData, GroupOfLengthsIsThePlainSum) {
  const Model& model = lower_limb();
  const State pose = test_pose(model);
  PlotSpec spec = knee_spec(Quantity::MuscleTendonLength);
  spec.muscles.clear();
  spec.groups = {"knee_ext"};
  const PlotData sum = compute_plot(model, pose, spec);
  spec.group_members = true;
  const PlotData members = compute_plot(model, pose, spec);
  for (std::size_t i = 0; i < sum.curves[0].y.size(); ++i) {
    double total = 0.0;
    for (const PlotCurve& c : members.curves) total += c.y[i];
    EXPECT_EQ(sum.curves[0].y[i], total);
  }
}

TEST(PlotData, MembersAlreadyPlottedAreNotRepeated) {
  const Model& model = lower_limb();
  PlotSpec spec = knee_spec(Quantity::TendonForce);
  spec.muscles = {"RF"};
  spec.groups = {"knee_ext"};
  spec.group_members = true;
  const PlotData data = compute_plot(model, State(model), spec);
  int rf = 0;
  for (const PlotCurve& c : data.curves) rf += c.label == "RF";
  EXPECT_EQ(rf, 1);
  EXPECT_EQ(data.curves.size(), test::group("knee_ext").size());
}

TEST(Plot, SnapshotIsKeptAfterAnEditWhileTheLiveCurveChanges) {
  Model model = lower_limb();
  const State pose(model);
  PlotSpec spec = knee_spec(Quantity::TendonForce);
  spec.coordinate = "ankle_angle";
  spec.from = degrees_to_radians(-30);
  spec.to = degrees_to_radians(20);
  spec.muscles = {"SOL", "TIBANT"};
  Plot plot(spec);
  plot.update(model, pose);
  const std::vector<double> before = plot.data().curves[0].y;
  plot.snapshot("pre");
  ASSERT_EQ(plot.data().curves.size(), 4u);
  EXPECT_EQ(plot.data().curves[2].label, "SOL (pre)");
  EXPECT_TRUE(plot.data().curves[2].snapshot);
  EXPECT_EQ(plot.live_curve_count(), 2u);

  // Lengthen the soleus tendon by 2 cm: less force through the range.
  const int sol = model.find_muscle("SOL");
  const double slack = model.parameter(sol, MuscleParameter::TendonSlackLength);
  model.muscles[sol].parameter(MuscleParameter::TendonSlackLength) = slack + 0.02;
  plot.update(model, pose);
  const PlotData& after = plot.data();
  ASSERT_EQ(after.curves.size(), 4u);
  EXPECT_EQ(after.curves[2].y, before);  // the snapshot is untouched
  int lower = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_LE(after.curves[0].y[i], before[i]);
    lower += after.curves[0].y[i] < before[i];
  }
  EXPECT_GT(lower, 0);
  EXPECT_EQ(after.curves[0].y, compute_plot(model, pose, spec).curves[0].y);
  // The tibialis anterior is not changed.
  EXPECT_EQ(after.curves[1].y, after.curves[3].y);

  // Same name replaces, another name adds, clear removes only snapshots.
  plot.snapshot("pre");
  EXPECT_EQ(plot.data().curves.size(), 4u);
  EXPECT_EQ(plot.data().curves[2].y, after.curves[0].y);
  plot.snapshot("post");
  EXPECT_EQ(plot.data().curves.size(), 6u);
  plot.clear_snapshots();
  EXPECT_EQ(plot.data().curves.size(), 2u);
}

TEST(Plot, SetSpecKeepsSnapshotsAndAFailedUpdateKeepsTheData) {
  const Model& model = lower_limb();
  const State pose(model);
  Plot plot(knee_spec(Quantity::Moment));
  plot.update(model, pose);
  plot.snapshot("pre");
  const std::size_t count = plot.data().curves.size();
  PlotSpec other = plot.spec();
  other.muscles = {"SOL"};
  plot.set_spec(other);
  plot.update(model, pose);
  EXPECT_EQ(plot.data().curves.size(), count - 4);  // one live curve, five snapshots
  EXPECT_EQ(plot.data().curves[0].label, "SOL");
  EXPECT_EQ(plot.data().curves[1].label, "RF (pre)");

  const PlotData kept = plot.data();
  PlotSpec bad = other;
  bad.muscles = {"NOSUCH"};
  plot.set_spec(bad);
  EXPECT_THROW(plot.update(model, pose), std::invalid_argument);
  EXPECT_EQ(plot.data().curves.size(), kept.curves.size() - 1);  // snapshots stay
}

std::string error_of(const PlotSpec& spec) {
  const Model& model = lower_limb();
  try {
    compute_plot(model, State(model), spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(PlotData, BadSpecsAreRefusedWithAClearMessage) {
  PlotSpec s = knee_spec(Quantity::Moment);
  s.coordinate = "elbow";
  EXPECT_NE(error_of(s).find("'elbow' is not a coordinate"), std::string::npos) << error_of(s);
  s = knee_spec(Quantity::Moment);
  s.coordinate = "";
  EXPECT_NE(error_of(s).find("names no coordinate"), std::string::npos) << error_of(s);
  s = knee_spec(Quantity::Moment);
  s.moment_coordinate = "wrist";
  EXPECT_NE(error_of(s).find("'wrist'"), std::string::npos) << error_of(s);
  s = knee_spec(Quantity::Moment);
  std::swap(s.from, s.to);
  EXPECT_NE(error_of(s).find("backwards"), std::string::npos) << error_of(s);
  s.to = s.from;
  EXPECT_NE(error_of(s).find("empty"), std::string::npos) << error_of(s);
  s = knee_spec(Quantity::Moment);
  s.to = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(s).find("finite"), std::string::npos) << error_of(s);
  s = knee_spec(Quantity::Moment);
  s.points = 1;
  EXPECT_NE(error_of(s).find("points"), std::string::npos) << error_of(s);
  s.points = kMaxPlotPoints + 1;
  EXPECT_NE(error_of(s).find("points"), std::string::npos) << error_of(s);
  s = knee_spec(Quantity::Moment);
  s.muscles = {"RF", "NOSUCH"};
  EXPECT_NE(error_of(s).find("unknown muscle 'NOSUCH'"), std::string::npos) << error_of(s);
  s = knee_spec(Quantity::Moment);
  s.groups = {"elbow_flex"};
  EXPECT_NE(error_of(s).find("unknown muscle group 'elbow_flex'"), std::string::npos);
  s = knee_spec(Quantity::Moment);
  s.muscles.clear();
  EXPECT_NE(error_of(s).find("no muscles"), std::string::npos) << error_of(s);
  // The pose of another model.
  PlotSpec ok = knee_spec(Quantity::Moment);
  State empty;
  EXPECT_THROW(compute_plot(lower_limb(), empty, ok), std::invalid_argument);
}

// Splits one CSV line with no quoted fields.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> result;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) result.push_back(field);
  return result;
}

TEST(PlotCsv, NumbersReadBackBitForBitEqualToTheEngine) {
  const Model& model = lower_limb();
  const State pose = test_pose(model);
  Plot plot(knee_spec(Quantity::MomentArm));
  plot.update(model, pose);
  plot.snapshot("pre");
  const PlotData& data = plot.data();
  std::stringstream csv(plot_csv(data));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const std::vector<std::string> header = fields(line);
  ASSERT_EQ(header.size(), data.curves.size() + 1);
  EXPECT_EQ(header[0], "knee_angle (deg)");
  EXPECT_EQ(header[1], "RF");
  EXPECT_EQ(header[data.curves.size()], "SOL (pre)");
  std::size_t row = 0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = fields(line);
    ASSERT_EQ(f.size(), header.size()) << line;
    EXPECT_EQ(std::strtod(f[0].c_str(), nullptr), data.curves[0].x[row]);
    for (std::size_t c = 0; c < data.curves.size(); ++c) {
      EXPECT_EQ(std::strtod(f[c + 1].c_str(), nullptr), data.curves[c].y[row]) << f[c + 1];
    }
    ++row;
  }
  EXPECT_EQ(row, data.curves[0].y.size());
}

TEST(PlotCsv, CurvesOfDifferentRangesGetTheirOwnXColumnsAndLabelsAreQuoted) {
  const Model& model = lower_limb();
  Plot plot(knee_spec(Quantity::Moment));
  plot.update(model, State(model));
  plot.snapshot("pre, 1990");
  PlotSpec shorter = plot.spec();
  shorter.points = 5;
  shorter.muscles = {"SOL"};
  plot.set_spec(shorter);
  plot.update(model, State(model));
  const std::string csv = plot_csv(plot.data());
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find("knee_angle (deg) [SOL],SOL,"), std::string::npos) << header;
  EXPECT_NE(header.find("\"RF (pre, 1990)\""), std::string::npos) << header;
  // A header and one row per point of the longest curve.
  int lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1 + knee_spec(Quantity::Moment).points);
}

}  // namespace
}  // namespace reconsim
