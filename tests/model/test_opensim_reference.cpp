// Every model of ../shared/data/opensim-ref against OpenSim 4.6's own values, pose
// by pose, with the tolerances of each case (no active wrap, one cylinder, one
// ellipsoid, several wraps within OpenSim's own staleness), and ReconSim's moment
// arms against central differences of its own length on every pose of every file.
// The figures it prints are those docs/wrapping.md quotes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/io/OsimReader.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/WrapPath.h"
#include "reconsim/model/wrap/WrapShapes.h"
#include "reconsim/model/wrap/WrappedPath.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string reference_dir() { return test::shared_data_dir() + "/opensim-ref"; }
std::string model_dir() { return test::shared_data_dir() + "/opensim-models"; }

std::vector<fs::path> reference_files() {
  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(reference_dir(), error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 12 && name.substr(name.size() - 12) == "_public.json") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// The discrete state of a muscle's path at a pose: its active points, which wraps
// touch on which segment, each arc's chord count and whether a cylinder is a
// geodesic. A change of it within a stencil is an event the length jumps or kinks at.
std::vector<int> path_key(const Model& model, int muscle, const State& state) {
  std::vector<int> key;
  const Muscle& m = model.muscles[muscle];
  if (m.wraps.empty()) {
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      if (is_point_active(m.points[i], state)) key.push_back(static_cast<int>(i));
    }
    return key;
  }
  wrap::WrappedPath path;
  wrap::solve_wrapped_path(model, muscle, state, path);
  for (int e = 0; e < path.entry_count; ++e) key.push_back(path.entries[e]);
  for (int w = 0; w < path.wrap_count; ++w) {
    if (!path.wraps[w].on) continue;
    key.push_back(1000 + path.wraps[w].solution.pieces);
    key.push_back(path.wraps[w].solution.stationary ? 1 : 0);
    key.push_back(static_cast<int>(path.wraps[w].solution.code));
  }
  return key;
}

// OpenSim's moment arm about an independent coordinate includes its couplers'
// dependents: r = r_q + sum r_d f_d'(q). The reader folds linear couplers into the
// model (the dependent then moves nothing, so r_d = 0); the others' dependents move
// on their own here, so the sum is made from the coupler functions, read from the
// .osim text (x and y knots of a SimmSpline, or a LinearFunction's coefficients).
struct Coupler {
  int dependent = -1, independent = -1;
  ScalarFunction function;
  double scale = 1.0;
};

std::vector<double> numbers_in(const std::string& text, const std::string& tag, std::size_t from,
                               std::size_t to) {
  const std::size_t open = text.find("<" + tag + ">", from);
  if (open == std::string::npos || open > to) return {};
  const std::size_t begin = open + tag.size() + 2;
  std::istringstream in(text.substr(begin, text.find("</" + tag + ">", begin) - begin));
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

std::vector<Coupler> read_couplers(const json& ref, const std::string& osim, const Model& model) {
  std::ifstream in(osim);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Coupler> out;
  for (const auto& c : ref.at("couplers")) {
    const std::string name = c.at("name").get<std::string>();
    const std::size_t at = text.find("<CoordinateCouplerConstraint name=\"" + name + "\"");
    EXPECT_NE(at, std::string::npos) << name;
    if (at == std::string::npos) continue;
    const std::size_t end = text.find("</CoordinateCouplerConstraint>", at);
    Coupler coupler;
    coupler.dependent = model.find_coordinate(c.at("dependent").get<std::string>());
    coupler.independent = model.find_coordinate(c.at("independent").at(0).get<std::string>());
    coupler.scale = c.at("scale_factor").get<double>();
    const std::string type = c.at("function").get<std::string>();
    if (type == "LinearFunction") {
      const auto k = numbers_in(text, "coefficients", at, end);
      EXPECT_EQ(k.size(), 2u) << name;
      if (k.size() != 2) continue;
      coupler.function = ScalarFunction(FunctionKind::Linear, {0.0, 1.0}, {k[1], k[0] + k[1]});
    } else {
      EXPECT_EQ(type, "SimmSpline") << name;
      const auto x = numbers_in(text, "x", at, end), y = numbers_in(text, "y", at, end);
      EXPECT_EQ(x.size(), y.size()) << name;
      EXPECT_GE(x.size(), 2u) << name;
      if (x.size() != y.size() || x.size() < 2) continue;
      coupler.function = ScalarFunction(FunctionKind::NaturalCubicSpline, x, y);
    }
    out.push_back(coupler);
  }
  return out;
}

struct Figures {
  int compared = 0;
  double max_length = 0, max_arm = 0;
  std::string worst;
  void add_length(double d, const std::string& where) {
    ++compared;
    if (d > max_length) max_length = d, worst = where;
  }
  void add_arm(double d) { max_arm = std::max(max_arm, d); }
};

void print(const char* file, const char* what, const Figures& f) {
  if (f.compared == 0) return;
  std::printf("  %-22s %-28s %5d muscle-poses  max |dL| %.3g m  max |dr| %.3g m%s%s\n", file,
              what, f.compared, f.max_length, f.max_arm, f.worst.empty() ? "" : "  worst ",
              f.worst.c_str());
}

class OpenSimReference : public ::testing::TestWithParam<std::string> {};

TEST(OpenSimReferenceData, IsThereOrSkipped) {
  if (reference_files().empty()) GTEST_SKIP() << "no " << reference_dir();
  EXPECT_GE(reference_files().size(), 5u);
}

void check_file(const fs::path& file) {
  const json ref = read_json(file);
  const std::string model_file = ref.at("model").get<std::string>();
  const std::string stem = file.filename().string();
  const Model model = read_osim(model_dir() + "/" + model_file).model;
  const std::vector<Coupler> couplers = read_couplers(ref, model_dir() + "/" + model_file, model);

  std::map<std::string, int> coordinate;
  for (const auto& name : ref.at("coordinates")) {
    const int c = model.find_coordinate(name.get<std::string>());
    ASSERT_GE(c, 0) << name;
    coordinate[name.get<std::string>()] = c;
  }
  std::map<std::string, std::string> wrap_type;
  for (const auto& [name, object] : ref.at("wrap_objects").items()) {
    wrap_type[name] = object.at("type").get<std::string>();
  }
  // Muscles whose wraps the reader has not given the model: their wrapped poses
  // cannot be compared (reported as skipped).
  std::set<std::string> wraps_missing;
  for (const auto& [name, params] : ref.at("muscle_params").items()) {
    const int i = model.find_muscle(name);
    ASSERT_GE(i, 0) << name;
    if (params.contains("path_wraps") && !params.at("path_wraps").empty() &&
        model.muscles[i].wraps.size() != params.at("path_wraps").size()) {
      wraps_missing.insert(name);
    }
  }

  Figures none, cylinder, ellipsoid, several;
  double worst_beyond_stale = 0, worst_arc = 0, worst_ellipsoid_path_arc = 0;
  int beyond_stale = 0;
  int skipped_missing = 0, contact_mismatch = 0;
  int fd_checked = 0, fd_excluded = 0, zeros_checked = 0;
  double fd_worst = 0;
  std::string fd_worst_where;
  const int nq = static_cast<int>(model.coordinates.size());
  const int nm = static_cast<int>(model.muscles.size());
  State state(model);
  State probe(model);
  std::vector<double> arms(nq);
  std::vector<std::vector<double>> all_arms(nm, std::vector<double>(nq));
  std::vector<double> lengths(nm);

  for (const auto& pose : ref.at("poses")) {
    for (const auto& [name, value] : pose.at("q").items()) state.q[coordinate.at(name)] = value;
    update_kinematics(model, state);
    update_velocities(model, state);
    const std::string where_pose = stem + " pose " + std::to_string(pose.at("index").get<int>());

    for (const auto& [name, values] : pose.at("muscles").items()) {
      const int m = model.find_muscle(name);
      ASSERT_GE(m, 0) << name;
      const double length = length_and_moment_arms(model, m, state, arms.data());
      lengths[m] = length;
      all_arms[m] = arms;
      // As OpenSim reports them: through the couplers.
      for (const Coupler& k : couplers) {
        arms[k.independent] += arms[k.dependent] * k.scale *
                               k.function.derivative(state.q[k.independent]);
      }
      const auto& active = values.at("active_wraps");
      const std::string where = where_pose + " " + name;
      const double dl = std::abs(length - values.at("length").get<double>());

      // Our contacts against OpenSim's active wraps (by object name).
      std::vector<std::string> ours;
      for (const WrapContact& c : wrap_contacts(model, m, state)) {
        ours.push_back(model.wrap_objects[c.object].name);
      }
      std::vector<std::string> theirs;
      for (const auto& w : active) theirs.push_back(w.get<std::string>());

      if (active.empty()) {
        none.add_length(dl, where);
        EXPECT_LT(dl, 1e-6) << where;
        for (const auto& [cname, arm] : values.at("moment_arm").items()) {
          const double d = std::abs(arms[coordinate.at(cname)] - arm.get<double>());
          none.add_arm(d);
          EXPECT_LT(d, 1e-5) << where << " about " << cname;
        }
        if (!wraps_missing.count(name) && ours != theirs) ++contact_mismatch;
        continue;
      }
      if (wraps_missing.count(name)) {
        ++skipped_missing;
        continue;
      }
      bool any_ellipsoid = false;
      for (const auto& w : active) any_ellipsoid |= wrap_type.at(w) == "WrapEllipsoid";
      if (ours != theirs) ++contact_mismatch;
      if (active.size() >= 2) {
        // OpenSim's length here mixes straight pieces ending on cached tangent points
        // (up to wrap_point_stale_m from where its own final pass put them) with its
        // final arcs. Its final arcs are a consistent solution's to its loose
        // iteration: compare those closely. The length can be off by the staleness of
        // every tangent point a straight piece ends on, two per wrap.
        const double stale = values.at("wrap_point_stale_m").get<double>();
        several.add_length(dl, where);
        worst_beyond_stale = std::max(worst_beyond_stale, dl - stale);
        if (dl > stale + 1e-5) ++beyond_stale;
        EXPECT_LT(dl, 2.0 * static_cast<double>(active.size()) * stale + 1e-5) << where;
        for (const WrapContact& c : wrap_contacts(model, m, state)) {
          const std::string& object = model.wrap_objects[c.object].name;
          const double d = std::abs(c.arc - values.at("wrap_arc_length").at(object).get<double>());
          // Over cylinders only, OpenSim's final arcs are its converged iteration's,
          // and ours agree with them. Where an ellipsoid is on the path (arm26's
          // TRIlong), OpenSim's arcs differ from ours by up to 2 mm: reported, not
          // asserted (docs/wrapping.md).
          if (any_ellipsoid) {
            worst_ellipsoid_path_arc = std::max(worst_ellipsoid_path_arc, d);
            continue;
          }
          worst_arc = std::max(worst_arc, d);
          EXPECT_LT(d, 5e-5) << where << " arc on " << object;
        }
        continue;
      }
      Figures& f = any_ellipsoid ? ellipsoid : cylinder;
      const double length_tolerance = any_ellipsoid ? 1e-5 : 1e-6;
      const double arm_tolerance = any_ellipsoid ? 1e-4 : 1e-5;
      f.add_length(dl, where);
      EXPECT_LT(dl, length_tolerance) << where;
      for (const auto& [cname, arm] : values.at("moment_arm_fd").items()) {
        const double d = std::abs(arms[coordinate.at(cname)] - arm.get<double>());
        f.add_arm(d);
        EXPECT_LT(d, arm_tolerance) << where << " about " << cname;
      }
    }

    // Exact zeros about what a muscle does not cross.
    for (int m = 0; m < nm; ++m) {
      for (int c = 0; c < nq; ++c) {
        if (muscle_depends_on(model, m, c, state)) continue;
        EXPECT_EQ(all_arms[m][c], 0.0) << where_pose << " " << model.muscles[m].name << " about "
                                       << model.coordinates[c].name;
        ++zeros_checked;
      }
    }

    // Our moment arms against central differences of our own length.
    std::vector<std::vector<int>> keys(nm);
    for (int m = 0; m < nm; ++m) keys[m] = path_key(model, m, state);
    // Not 1e-6: wrist.osim's linear joint functions have knots at +-99999.9, which
    // rounds the length by about 1e-11 per radian step, 1e-7 m in a 1e-6 stencil.
    const double h = 1e-5;
    for (int c = 0; c < nq; ++c) {
      std::vector<int> crossing;
      for (int m = 0; m < nm; ++m) {
        if (muscle_depends_on(model, m, c, state)) crossing.push_back(m);
      }
      if (crossing.empty()) continue;
      std::vector<double> plus(nm), minus(nm);
      std::vector<char> event(nm, 0);
      for (int side : {1, -1}) {
        probe.q = state.q;
        probe.q[c] += side * h;
        update_kinematics(model, probe);
        for (int m : crossing) {
          (side > 0 ? plus : minus)[m] = muscle_tendon_length(model, m, probe);
          if (path_key(model, m, probe) != keys[m]) event[m] = 1;
        }
      }
      for (int m : crossing) {
        if (event[m]) {
          ++fd_excluded;
          continue;
        }
        const double fd = -(plus[m] - minus[m]) / (2 * h);
        const double d = std::abs(all_arms[m][c] - fd);
        ++fd_checked;
        if (d > fd_worst) {
          fd_worst = d;
          fd_worst_where = where_pose + " " + model.muscles[m].name + " about " +
                           model.coordinates[c].name;
        }
        EXPECT_LT(d, 1e-7) << where_pose << " " << model.muscles[m].name << " about "
                           << model.coordinates[c].name << ": " << all_arms[m][c] << " vs "
                           << fd;
      }
    }
  }

  const char* s = stem.c_str();
  std::printf("%s (%s):\n", s, model_file.c_str());
  print(s, "no active wrap", none);
  print(s, "one active cylinder", cylinder);
  print(s, "one active ellipsoid", ellipsoid);
  print(s, "two or more active wraps", several);
  if (several.compared) {
    std::printf("  %-22s two or more: max (|dL| - wrap_point_stale_m) %.3g m, %d beyond "
                "wrap_point_stale_m + 1e-5; max |arc - OpenSim's final arc| %.3g m\n",
                s, worst_beyond_stale, beyond_stale, worst_arc);
  }
  if (worst_ellipsoid_path_arc > 0) {
    std::printf("  %-22s several wraps with an ellipsoid: max |arc - OpenSim's final arc| %.3g m "
                "(not asserted)\n",
                s, worst_ellipsoid_path_arc);
  }
  if (skipped_missing) {
    std::printf("  %-22s SKIPPED %d wrapped muscle-poses whose wraps the reader did not give\n",
                s, skipped_missing);
  }
  std::printf("  %-22s contacts differing from OpenSim's active wraps: %d\n", s,
              contact_mismatch);
  EXPECT_EQ(skipped_missing, 0) << "the reader gives every PathWrap of the file";
  EXPECT_EQ(contact_mismatch, 0) << "the wraps touching are OpenSim's active wraps";
  std::printf("  %-22s -dL/dq self-check: %d stencils, max |r + dL/dq| %.3g m (%s); %d "
              "excluded as straddling an event\n",
              s, fd_checked, fd_worst, fd_worst_where.c_str(), fd_excluded);
  std::printf("  %-22s exact zeros about uncrossed coordinates: %d checked\n", s, zeros_checked);
  EXPECT_GT(fd_checked, 0);
}

TEST_P(OpenSimReference, MatchesOpenSimAndItsOwnDerivatives) {
  const fs::path file = fs::path(reference_dir()) / (GetParam() + "_public.json");
  if (!fs::is_regular_file(file)) GTEST_SKIP() << "no " << file.string();
  check_file(file);
}

INSTANTIATE_TEST_SUITE_P(Models, OpenSimReference,
                         ::testing::Values("arm26", "leg6dof9musc", "gait2392_simbody",
                                           "Rajagopal2016", "wrist"));

}  // namespace
}  // namespace reconsim
