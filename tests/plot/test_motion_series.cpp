// Muscle quantities along a motion (section 7.3): each frame's values are the engine's at
// the mapped pose, the analytic muscle-tendon velocity agrees with finite differences of
// the length in time, the normalized length is 1 at the anatomical position, and the walk
// of ../shared/data played through the shipped model's right leg gives finite lengths for
// every muscle with the walk's knee flexion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "common/ShippedModel.h"
#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"
#include "reconsim/plot/MotionSeries.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;
using test::coordinate;
using test::lower_limb;

constexpr double kTwoPi = 2 * kPi;

// Every coordinate of the shipped model as a smooth periodic curve inside its range (no
// clamping), in degrees, with columns named after the coordinates (identity mapping). The
// times are uneven when `jitter` (a fraction of a step) is not 0.
struct Curve {
  const char* coordinate;
  double mean, amplitude, phase;  // degrees, degrees, radians
};
const Curve kCurves[] = {
    {"hip_flexion", 30, 35, 0.0}, {"hip_adduction", -10, 15, 0.5}, {"hip_rotation", 0, 10, 1.0},
    {"knee_angle", -45, 40, 1.5}, {"ankle_angle", 5, 25, 2.0},     {"subtalar_angle", 0, 8, 2.5},
    {"mtp_angle", 0, 20, 3.0},
};

double curve_value(const Curve& c, double t) {
  return c.mean + c.amplitude * std::sin(kTwoPi * t + c.phase);
}
double curve_rate_si(const Curve& c, double t) {
  return degrees_to_radians(c.amplitude * kTwoPi * std::cos(kTwoPi * t + c.phase));
}

Motion smooth_motion(int frames, double jitter) {
  Motion m;
  m.header = {"smooth", "version=1"};
  m.in_degrees = true;
  for (const Curve& c : kCurves) m.names.push_back(c.coordinate);
  for (int i = 0; i < frames; ++i) {
    const double t = (i + jitter * std::sin(3.0 * i)) / (frames - 1);
    m.time.push_back(t);
    std::vector<double> row;
    for (const Curve& c : kCurves) row.push_back(curve_value(c, t));
    m.rows.push_back(row);
  }
  return m;
}

MotionSeriesSpec spec_of(const char* quantity, std::vector<std::string> muscles = {}) {
  MotionSeriesSpec spec;
  spec.quantity = *parse_motion_quantity(quantity);
  spec.muscles = std::move(muscles);
  return spec;
}

// Which of a muscle's points are in its path at a pose: finite differences of the length are
// only meaningful where this does not change between neighbouring frames.
std::vector<bool> active_points(const Model& model, int muscle, const State& state) {
  std::vector<bool> active;
  for (const PathPoint& p : model.muscles[muscle].points)
    active.push_back(is_point_active(p, state));
  return active;
}

TEST(MotionSeries, QuantityNamesReadBack) {
  const std::vector<std::string> names = motion_quantity_names();
  EXPECT_EQ(names.front(), "muscle_tendon_length");
  EXPECT_NE(std::find(names.begin(), names.end(), "muscle_tendon_velocity"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "tendon_force"), names.end());
  for (const std::string& name : names) {
    const std::optional<MotionQuantity> q = parse_motion_quantity(name);
    ASSERT_TRUE(q) << name;
    EXPECT_EQ(to_string(*q), name);
  }
  // The names before Lua API 0.5.0 are refused, with the new name in the message.
  EXPECT_FALSE(parse_motion_quantity("mt_length"));
  EXPECT_EQ(renamed_motion_quantity("mt_length"), "muscle_tendon_length");
  EXPECT_EQ(unknown_motion_quantity_message("mt_velocity"),
            "quantity 'mt_velocity' is now 'muscle_tendon_velocity'");
  EXPECT_EQ(renamed_motion_quantity("tendon_force"), "");
  EXPECT_FALSE(parse_motion_quantity("mt_lenght"));
  EXPECT_NE(unknown_motion_quantity_message("mt_lenght").find("known: muscle_tendon_length, "),
            std::string::npos);
  EXPECT_EQ(motion_quantity_unit(*parse_motion_quantity("muscle_tendon_velocity")), "m/s");
  EXPECT_EQ(motion_quantity_unit(*parse_motion_quantity("muscle_tendon_length_normalized")), "");
  EXPECT_EQ(motion_quantity_unit(*parse_motion_quantity("muscle_tendon_length")), "m");
}

TEST(MotionSeries, EachFrameIsTheEnginesValueAtTheMappedPose) {
  const Model& model = lower_limb();
  const Motion motion = smooth_motion(41, 0.0);
  const ResolvedMapping mapping = resolve_mapping(CoordinateMapping{}, model, motion);
  ASSERT_EQ(mapping.maps.size(), model.coordinates.size());
  MotionSeriesSpec arm = spec_of("moment_arm");
  arm.moment_coordinate = "knee_angle";
  const MotionSeries lengths =
      compute_motion_series(model, State(model), motion, mapping, spec_of("muscle_tendon_length"));
  const MotionSeries arms = compute_motion_series(model, State(model), motion, mapping, arm);
  const MotionSeries forces = compute_motion_series(model, State(model), motion, mapping,
                                                    spec_of("tendon_force", {"SOL", "VASINT"}));
  ASSERT_EQ(lengths.labels.size(), model.muscles.size());
  EXPECT_EQ(forces.labels, (std::vector<std::string>{"SOL", "VASINT"}));
  EXPECT_EQ(lengths.time, motion.time);
  State state(model);
  for (std::size_t f : {0u, 7u, 23u, 40u}) {
    apply_motion_frame(model, motion, mapping, f, state);
    evaluate_pose(model, state);
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      EXPECT_EQ(lengths.values[m][f], state.muscles[m].muscle_tendon_length) << f << " " << m;
      EXPECT_EQ(arms.values[m][f], state.moment_arm(static_cast<int>(m), coordinate("knee_angle")));
    }
    // The equilibrium solver may start elsewhere, so the force agrees to its tolerance.
    const double sol = state.muscles[test::muscle("SOL")].tendon_force;
    EXPECT_NEAR(forces.values[0][f], sol, 1e-6 * (1 + std::abs(sol)));
    // The coordinates as the model took them: the motion's values in radians.
    for (std::size_t k = 0; k < lengths.coordinates.size(); ++k) {
      const int c = model.find_coordinate(lengths.coordinates[k]);
      EXPECT_EQ(lengths.coordinate_values[k][f], state.q[c]);
      EXPECT_EQ(lengths.clamped_frames[k], 0);
    }
  }
}

TEST(MotionSeries, AnalyticVelocityMatchesFiniteDifferencesOfTheLength) {
  const Model& model = lower_limb();
  for (double jitter : {0.0, 0.3}) {
    SCOPED_TRACE(jitter ? "uneven time steps" : "even time steps");
    const Motion motion = smooth_motion(2001, jitter);
    const ResolvedMapping mapping = resolve_mapping(CoordinateMapping{}, model, motion);
    const State pose(model);
    const MotionSeries length =
        compute_motion_series(model, pose, motion, mapping, spec_of("muscle_tendon_length"));
    const MotionSeries velocity =
        compute_motion_series(model, pose, motion, mapping, spec_of("muscle_tendon_velocity"));
    const MotionSeries normalized =
        compute_motion_series(model, pose, motion, mapping, spec_of("muscle_tendon_velocity_normalized"));
    State anatomical(model);
    evaluate_pose(model, anatomical);

    State state(model);
    std::vector<std::vector<bool>> before, here, after;
    int compared = 0, moving = 0;
    double worst_fd = 0, worst_exact = 0, peak = 0;
    const std::size_t n = motion.frame_count();
    for (std::size_t f = 1; f + 1 < n; ++f) {
      std::vector<std::vector<bool>> patterns[3];
      for (int d = -1; d <= 1; ++d) {
        apply_motion_frame(model, motion, mapping, f + d, state);
        for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
          patterns[d + 1].push_back(active_points(model, m, state));
        }
      }
      apply_motion_frame(model, motion, mapping, f, state);
      evaluate_pose(model, state);
      const double t0 = motion.time[f - 1], t1 = motion.time[f], t2 = motion.time[f + 1];
      for (std::size_t m = 0; m < model.muscles.size(); ++m) {
        const double v = velocity.values[m][f];
        peak = std::max(peak, std::abs(v));
        // The velocity from the exact coordinate rates: checks dq/dt and the sum.
        double exact = 0;
        for (const Curve& c : kCurves) {
          exact -= state.moment_arm(static_cast<int>(m), coordinate(c.coordinate)) *
                   curve_rate_si(c, t1);
        }
        worst_exact = std::max(worst_exact, std::abs(v - exact));
        EXPECT_EQ(normalized.values[m][f], v / anatomical.muscles[m].muscle_tendon_length) << m;
        if (patterns[0][m] != patterns[1][m] || patterns[1][m] != patterns[2][m]) continue;
        // Central differences of the length in time (the quadratic through three frames).
        const double h1 = t1 - t0, h2 = t2 - t1;
        const double fd = -h2 / (h1 * (h1 + h2)) * length.values[m][f - 1] +
                          (h2 - h1) / (h1 * h2) * length.values[m][f] +
                          h1 / (h2 * (h1 + h2)) * length.values[m][f + 1];
        worst_fd = std::max(worst_fd, std::abs(v - fd));
        ++compared;
        if (std::abs(v) > 0.01) ++moving;
      }
    }
    // Every muscle shortens and lengthens at up to tenths of a metre per second here; the
    // two estimates agree to second order in a half-millisecond step.
    EXPECT_GT(peak, 0.1);
    EXPECT_GT(moving, compared / 2);
    EXPECT_GT(compared, static_cast<int>(0.95 * (n - 2) * model.muscles.size()));
    EXPECT_LT(worst_fd, 1e-5 * peak) << "peak " << peak;
    EXPECT_LT(worst_exact, 1e-5 * peak) << "peak " << peak;
  }
}

TEST(MotionSeries, NormalizedLengthIsOneAtTheAnatomicalPosition) {
  const Model& model = lower_limb();
  Motion motion = smooth_motion(5, 0.0);
  for (double& v : motion.rows[2]) v = 0.0;  // frame 2: every coordinate at 0
  const ResolvedMapping mapping = resolve_mapping(CoordinateMapping{}, model, motion);
  const MotionSeries normalized =
      compute_motion_series(model, State(model), motion, mapping, spec_of("muscle_tendon_length_normalized"));
  const MotionSeries length =
      compute_motion_series(model, State(model), motion, mapping, spec_of("muscle_tendon_length"));
  State anatomical(model);
  evaluate_pose(model, anatomical);
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    EXPECT_EQ(normalized.values[m][2], 1.0) << model.muscles[m].name;
    for (std::size_t f = 0; f < motion.frame_count(); ++f) {
      EXPECT_EQ(normalized.values[m][f],
                length.values[m][f] / anatomical.muscles[m].muscle_tendon_length);
    }
  }
  // Away from it, some muscle is longer and some shorter than at the anatomical position.
  double low = 2, high = 0;
  for (const std::vector<double>& curve : normalized.values) {
    low = std::min(low, curve[0]);
    high = std::max(high, curve[0]);
  }
  EXPECT_LT(low, 0.95);
  EXPECT_GT(high, 1.05);
}

TEST(MotionSeries, BadRequestsAreRefusedWithAMessage) {
  const Model& model = lower_limb();
  const Motion motion = smooth_motion(5, 0.0);
  const ResolvedMapping mapping = resolve_mapping(CoordinateMapping{}, model, motion);
  const State pose(model);
  auto message = [&](const MotionSeriesSpec& spec, const Motion* other = nullptr) {
    try {
      compute_motion_series(model, pose, other ? *other : motion, mapping, spec);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(spec_of("muscle_tendon_length", {"SOL", "NOSUCH"})).find("unknown muscle 'NOSUCH'"),
            std::string::npos);
  EXPECT_NE(message(spec_of("moment_arm")).find("needs the coordinate"), std::string::npos);
  MotionSeriesSpec arm = spec_of("moment");
  arm.moment_coordinate = "elbow";
  EXPECT_NE(message(arm).find("unknown coordinate 'elbow'"), std::string::npos);
  Motion empty = motion;
  empty.time.clear();
  empty.rows.clear();
  EXPECT_NE(message(spec_of("muscle_tendon_length"), &empty).find("no frames"), std::string::npos);
  EXPECT_THROW(compute_motion_series(model, State(), motion, mapping, spec_of("muscle_tendon_length")),
               std::invalid_argument);
}

TEST(MotionSeries, CsvAndStorageReadBackExactly) {
  const Model& model = lower_limb();
  const Motion motion = smooth_motion(9, 0.2);
  const ResolvedMapping mapping = resolve_mapping(CoordinateMapping{}, model, motion);
  const MotionSeries series = compute_motion_series(model, State(model), motion, mapping,
                                                    spec_of("muscle_tendon_velocity", {"SOL", "MEDGAS"}));
  std::istringstream csv(motion_series_csv(series));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "time (s),SOL,MEDGAS");
  for (std::size_t f = 0; f < series.time.size(); ++f) {
    ASSERT_TRUE(std::getline(csv, line));
    std::vector<double> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, ',');) {
      fields.push_back(std::strtod(field.c_str(), nullptr));
    }
    ASSERT_EQ(fields.size(), 3u);
    EXPECT_EQ(fields[0], series.time[f]);
    EXPECT_EQ(fields[1], series.values[0][f]);
    EXPECT_EQ(fields[2], series.values[1][f]);
  }
  EXPECT_FALSE(std::getline(csv, line));

  const Motion stored = parse_motion(format_sto(motion_series_to_motion(series)), "v.sto");
  EXPECT_FALSE(stored.in_degrees);
  EXPECT_EQ(stored.names, series.labels);
  EXPECT_EQ(stored.time, series.time);
  for (std::size_t f = 0; f < series.time.size(); ++f) {
    EXPECT_EQ(stored.rows[f][0], series.values[0][f]);
    EXPECT_EQ(stored.rows[f][1], series.values[1][f]);
  }
}

TEST(MotionSeries, TheWalkThroughTheShippedModelsRightLeg) {
  const std::string path = test::shared_data_dir() + "/opensim-models/subject01_walk1_ik.mot";
  if (!fs::exists(path)) GTEST_SKIP() << "no " << path;
  const Model& model = lower_limb();
  const Motion walk = read_motion(path);
  const ResolvedMapping mapping = resolve_mapping(opensim_gait_to_lower_limb_1990(), model, walk);
  const State pose(model);
  const MotionSeries lengths =
      compute_motion_series(model, pose, walk, mapping, spec_of("muscle_tendon_length"));
  const MotionSeries velocities =
      compute_motion_series(model, pose, walk, mapping, spec_of("muscle_tendon_velocity"));
  const MotionSeries normalized =
      compute_motion_series(model, pose, walk, mapping, spec_of("muscle_tendon_length_normalized"));
  ASSERT_EQ(lengths.values.size(), 44u);
  for (std::size_t m = 0; m < lengths.values.size(); ++m) {
    ASSERT_EQ(lengths.values[m].size(), 211u);
    for (std::size_t f = 0; f < 211; ++f) {
      ASSERT_TRUE(std::isfinite(lengths.values[m][f]) && lengths.values[m][f] > 0.01)
          << lengths.labels[m] << " frame " << f;
      ASSERT_TRUE(std::isfinite(velocities.values[m][f])) << lengths.labels[m] << " frame " << f;
      // Walking stretches no muscle-tendon unit by half or shortens it to half.
      ASSERT_GT(normalized.values[m][f], 0.5) << lengths.labels[m];
      ASSERT_LT(normalized.values[m][f], 1.5) << lengths.labels[m];
    }
  }

  // The knee as the model took it: the walk's knee_angle_r, same sign (flexion negative in
  // both), held at 0 where the walk hyperextends by a degree.
  const auto knee = std::find(lengths.coordinates.begin(), lengths.coordinates.end(), "knee_angle");
  ASSERT_NE(knee, lengths.coordinates.end());
  const std::size_t k = static_cast<std::size_t>(knee - lengths.coordinates.begin());
  const std::vector<double>& model_knee = lengths.coordinate_values[k];
  const int column = walk.find_column("knee_angle_r");
  double walk_min = 1e9, walk_max = -1e9;
  for (const std::vector<double>& row : walk.rows) {
    walk_min = std::min(walk_min, row[column]);
    walk_max = std::max(walk_max, row[column]);
  }
  const double model_min = *std::min_element(model_knee.begin(), model_knee.end());
  const double model_max = *std::max_element(model_knee.begin(), model_knee.end());
  EXPECT_EQ(model_min, from_file_units(walk_min, kDegreesPerRadian));
  EXPECT_EQ(model_max, std::min(0.0, from_file_units(walk_max, kDegreesPerRadian)));
  EXPECT_NEAR(radians_to_degrees(-model_min), 70, 1.0);  // peak flexion in swing
  EXPECT_NEAR(radians_to_degrees(-model_max), 0, 1e-12);
  int hyperextended = 0;
  for (const std::vector<double>& row : walk.rows) hyperextended += row[column] > 0;
  EXPECT_EQ(lengths.clamped_frames[k], hyperextended);
  EXPECT_GT(hyperextended, 0);

  // The knee extensors are longest in swing's flexion and the knee flexes ~70 degrees: the
  // vasti's normalized length follows the knee.
  const int vasint = static_cast<int>(
      std::find(lengths.labels.begin(), lengths.labels.end(), "VASINT") - lengths.labels.begin());
  ASSERT_LT(vasint, 44);
  const std::size_t deepest = static_cast<std::size_t>(
      std::min_element(model_knee.begin(), model_knee.end()) - model_knee.begin());
  const std::vector<double>& vas = normalized.values[vasint];
  EXPECT_EQ(static_cast<std::size_t>(std::max_element(vas.begin(), vas.end()) - vas.begin()),
            deepest);
}

}  // namespace
}  // namespace reconsim
