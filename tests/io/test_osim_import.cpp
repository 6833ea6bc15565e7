// OpenSim .osim import. The OpenSim models of ../shared/data import
// with every body, joint, coordinate and muscle the XML holds (counted here with
// pugixml); body placements and muscle-tendon lengths equal a reference this test
// computes from the XML by OpenSim's semantics, written from scratch below (offset
// frames, Simbody's function-based mobilizer: R = R1 R2 R3 body-fixed, then the
// translations along the parent frame's axes; conditional and moving path points);
// moment arms equal -dL/dq; and bad input gives an error or a warning with its line.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <pugixml.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/io/OsimMuscleCurves.h"
#include "reconsim/io/OsimReader.h"
#include "reconsim/io/ParseError.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::string osim_dir() {
  return test::shared_data_dir() + "/opensim-models";
}

#define SKIP_WITHOUT_OSIM_DATA() \
  if (!fs::is_directory(osim_dir())) GTEST_SKIP() << "no " << osim_dir();

// ---------------------------------------------------------------------------------
// The reference: OpenSim's kinematics from the XML, independent of the importer.

std::vector<double> numbers(const pugi::xml_node& node) {
  std::vector<double> out;
  std::istringstream in(node.child_value());
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

Eigen::Vector3d vec3(const pugi::xml_node& node) {
  const std::vector<double> v = numbers(node);
  if (v.size() != 3) return Eigen::Vector3d::Zero();
  return {v[0], v[1], v[2]};
}

std::string last_component(std::string path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string trimmed(const pugi::xml_node& node) {
  std::istringstream in(node.child_value());
  std::string word;
  in >> word;
  return word;
}

bool is_function(const pugi::xml_node& n) {
  for (const char* t : {"Constant", "LinearFunction", "SimmSpline", "NaturalCubicSpline",
                        "PiecewiseLinearFunction", "MultiplierFunction", "PolynomialFunction"}) {
    if (std::strcmp(n.name(), t) == 0) return true;
  }
  return false;
}

pugi::xml_node function_in(const pugi::xml_node& holder) {
  for (pugi::xml_node c : holder.children()) {
    if (c.type() != pugi::node_element) continue;
    if (is_function(c)) return c;
    if (std::strcmp(c.name(), "function") == 0) return function_in(c);
  }
  return {};
}

class Reference {
 public:
  explicit Reference(const std::string& path) {
    EXPECT_TRUE(doc_.load_file(path.c_str()));
    model_ = doc_.child("OpenSimDocument").child("Model");
    for (pugi::xpath_node x : model_.select_nodes(".//Coordinate")) {
      coordinates_[x.node().attribute("name").as_string()] = x.node();
    }
    // 4.x joints in the JointSet; 3.x joints inside their child bodies.
    for (pugi::xml_node j : model_.child("JointSet").child("objects").children()) {
      if (j.type() == pugi::node_element) add_joint_4x(j);
    }
    for (pugi::xml_node b : model_.child("BodySet").child("objects").children("Body")) {
      for (pugi::xml_node j : b.child("Joint").children()) {
        if (j.type() == pugi::node_element) add_joint_3x(j, b.attribute("name").as_string());
      }
    }
  }

  const std::map<std::string, pugi::xml_node>& coordinates() const { return coordinates_; }
  pugi::xml_node model() const { return model_; }

  double value(const pugi::xml_node& f, double x) const {
    const std::string type = f.name();
    if (type == "Constant") return numbers(f.child("value")).at(0);
    if (type == "LinearFunction") {
      const auto c = numbers(f.child("coefficients"));
      return c.at(0) * x + c.at(1);
    }
    if (type == "PolynomialFunction") {
      double v = 0.0;
      for (double c : numbers(f.child("coefficients"))) v = v * x + c;
      return v;
    }
    if (type == "MultiplierFunction") {
      return numbers(f.child("scale")).at(0) * value(function_in(f), x);
    }
    const auto xs = numbers(f.child("x")), ys = numbers(f.child("y"));
    if (type == "PiecewiseLinearFunction") {
      const std::size_t n = xs.size();
      std::size_t k = 0;
      if (x >= xs[n - 1]) {
        k = n - 2;
      } else {
        while (k + 2 < n && x >= xs[k + 1]) ++k;
      }
      return ys[k] + (x - xs[k]) * (ys[k + 1] - ys[k]) / (xs[k + 1] - xs[k]);
    }
    // SimmSpline and NaturalCubicSpline: SIMM's spline, which ScalarFunction is.
    auto found = splines_.find(f.offset_debug());
    if (found == splines_.end()) {
      found =
          splines_
              .emplace(f.offset_debug(), ScalarFunction(FunctionKind::NaturalCubicSpline, xs, ys))
              .first;
    }
    return found->second.value(x);
  }

  // A body's frame in ground: x_ground = T * x_body.
  Eigen::Isometry3d body_in_ground(const std::string& body,
                                   const std::map<std::string, double>& q) const {
    if (body == "ground") return Eigen::Isometry3d::Identity();
    const JointRef& j = joints_.at(body);
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (int i = 0; i < 6; ++i) {
      const Axis& a = j.axes[i];
      const double x = a.coordinate.empty() ? 0.0 : q.at(a.coordinate);
      const double v = a.function ? value(a.function, x) : (a.coordinate.empty() ? 0.0 : x);
      if (i < 3) {
        r = r * Eigen::AngleAxisd(v, a.axis.normalized()).toRotationMatrix();
      } else {
        t += v * a.axis.normalized();
      }
    }
    Eigen::Isometry3d x_fm = Eigen::Isometry3d::Identity();
    x_fm.linear() = r;
    x_fm.translation() = t;
    return body_in_ground(j.parent, q) * j.parent_frame * x_fm * j.child_frame.inverse();
  }

  Eigen::Vector3d point_in_ground(const pugi::xml_node& p,
                                  const std::map<std::string, double>& q) const {
    std::string body = trimmed(p.child("body"));
    if (body.empty()) body = last_component(trimmed(p.child("socket_parent_frame")));
    Eigen::Vector3d x = vec3(p.child("location"));
    if (std::strcmp(p.name(), "MovingPathPoint") == 0) {
      const char* const loc[] = {"x_location", "y_location", "z_location"};
      const char* const co3[] = {"x_coordinate", "y_coordinate", "z_coordinate"};
      const char* const co4[] = {"socket_x_coordinate", "socket_y_coordinate",
                                 "socket_z_coordinate"};
      for (int k = 0; k < 3; ++k) {
        const pugi::xml_node f = function_in(p.child(loc[k]));
        if (!f) continue;
        std::string c = trimmed(p.child(co3[k]));
        if (c.empty()) c = last_component(trimmed(p.child(co4[k])));
        x[k] = value(f, c.empty() ? 0.0 : q.at(c));
      }
    }
    return body_in_ground(body, q) * x;
  }

  bool active(const pugi::xml_node& p, const std::map<std::string, double>& q) const {
    if (std::strcmp(p.name(), "ConditionalPathPoint") != 0) return true;
    std::string c = trimmed(p.child("coordinate"));
    if (c.empty()) c = last_component(trimmed(p.child("socket_coordinate")));
    const auto r = numbers(p.child("range"));
    return q.at(c) >= r.at(0) && q.at(c) <= r.at(1);
  }

  double muscle_length(const pugi::xml_node& muscle, const std::map<std::string, double>& q) const {
    double length = 0.0;
    bool first = true;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (pugi::xml_node p :
         muscle.child("GeometryPath").child("PathPointSet").child("objects").children()) {
      if (p.type() != pugi::node_element || !active(p, q)) continue;
      const Eigen::Vector3d x = point_in_ground(p, q);
      if (!first) length += (x - previous).norm();
      previous = x;
      first = false;
    }
    return length;
  }

  std::vector<pugi::xml_node> muscles() const {
    std::vector<pugi::xml_node> out;
    for (pugi::xml_node f : model_.child("ForceSet").child("objects").children()) {
      if (f.child("GeometryPath")) out.push_back(f);
    }
    return out;
  }

 private:
  struct Axis {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    std::string coordinate;
    pugi::xml_node function;  // null: the coordinate itself
  };
  struct JointRef {
    std::string parent;
    Eigen::Isometry3d parent_frame = Eigen::Isometry3d::Identity();  // F in the parent body
    Eigen::Isometry3d child_frame = Eigen::Isometry3d::Identity();   // M in the child body
    Axis axes[6];
  };

  static Eigen::Isometry3d frame(const Eigen::Vector3d& t, const Eigen::Vector3d& xyz) {
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.linear() = (Eigen::AngleAxisd(xyz.x(), Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd(xyz.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(xyz.z(), Eigen::Vector3d::UnitZ()))
                     .toRotationMatrix();
    x.translation() = t;
    return x;
  }

  void read_axes(const pugi::xml_node& j, JointRef& ref) {
    const std::string type = j.name();
    std::vector<std::string> coords;
    for (pugi::xpath_node c : j.select_nodes(".//Coordinate")) {
      coords.push_back(c.node().attribute("name").as_string());
    }
    for (int i = 0; i < 6; ++i) ref.axes[i].axis = Eigen::Vector3d::Unit(i % 3);
    if (type == "CustomJoint") {
      const char* const names[] = {"rotation1",    "rotation2",    "rotation3",
                                   "translation1", "translation2", "translation3"};
      for (pugi::xml_node ta : j.child("SpatialTransform").children("TransformAxis")) {
        for (int i = 0; i < 6; ++i) {
          if (std::strcmp(ta.attribute("name").as_string(), names[i]) != 0) continue;
          ref.axes[i].axis = vec3(ta.child("axis"));
          ref.axes[i].coordinate = trimmed(ta.child("coordinates"));
          ref.axes[i].function = function_in(ta);
        }
      }
    } else if (type == "PinJoint") {
      ref.axes[0].axis = Eigen::Vector3d::UnitZ();
      ref.axes[0].coordinate = coords.at(0);
    } else if (type == "BallJoint") {
      for (int i = 0; i < 3; ++i) ref.axes[i].coordinate = coords.at(i);
    } else {
      EXPECT_EQ(type, "WeldJoint") << "the reference does not know " << type;
    }
  }

  // A 4.x frame socket: one of the joint's offset frames, or a body.
  std::pair<std::string, Eigen::Isometry3d> resolve(const pugi::xml_node& j,
                                                    const std::string& socket) const {
    const std::string name = last_component(socket);
    for (pugi::xml_node f : j.child("frames").children("PhysicalOffsetFrame")) {
      if (name != f.attribute("name").as_string()) continue;
      auto base = resolve(j, trimmed(f.child("socket_parent")));
      return {base.first,
              base.second * frame(vec3(f.child("translation")), vec3(f.child("orientation")))};
    }
    return {name, Eigen::Isometry3d::Identity()};
  }

  void add_joint_4x(const pugi::xml_node& j) {
    JointRef ref;
    const auto parent = resolve(j, trimmed(j.child("socket_parent_frame")));
    const auto child = resolve(j, trimmed(j.child("socket_child_frame")));
    ref.parent = parent.first;
    ref.parent_frame = parent.second;
    ref.child_frame = child.second;
    read_axes(j, ref);
    joints_[child.first] = ref;
  }

  void add_joint_3x(const pugi::xml_node& j, const std::string& child) {
    JointRef ref;
    ref.parent = trimmed(j.child("parent_body"));
    ref.parent_frame =
        frame(vec3(j.child("location_in_parent")), vec3(j.child("orientation_in_parent")));
    ref.child_frame = frame(vec3(j.child("location")), vec3(j.child("orientation")));
    read_axes(j, ref);
    joints_[child] = ref;
  }

  pugi::xml_document doc_;
  pugi::xml_node model_;
  std::map<std::string, pugi::xml_node> coordinates_;
  std::map<std::string, JointRef> joints_;  // by child body
  mutable std::map<std::ptrdiff_t, ScalarFunction> splines_;
};

// A pose: every coordinate uniformly inside its range, then the coordinates that
// linear CoordinateCouplerConstraints drive set from theirs, as OpenSim enforces them.
std::map<std::string, double> random_pose(const Reference& ref, std::mt19937& rng) {
  std::map<std::string, double> q;
  for (const auto& [name, node] : ref.coordinates()) {
    const auto r = numbers(node.child("range"));
    std::uniform_real_distribution<double> u(r.at(0), r.at(1));
    q[name] = u(rng);
  }
  for (pugi::xml_node c : ref.model()
                              .child("ConstraintSet")
                              .child("objects")
                              .children("CoordinateCouplerConstraint")) {
    const pugi::xml_node f = function_in(c.child("coupled_coordinates_function"));
    const auto scale = numbers(c.child("scale_factor"));
    q[trimmed(c.child("dependent_coordinate_name"))] =
        (scale.empty() ? 1.0 : scale[0]) *
        ref.value(f, q.at(trimmed(c.child("independent_coordinate_names"))));
  }
  return q;
}

void set_pose(const Model& model, const std::map<std::string, double>& q, State& state) {
  for (const auto& [name, value] : q) {
    const int c = model.find_coordinate(name);
    ASSERT_GE(c, 0) << name;
    state.q[c] = value;
  }
  update_kinematics(model, state);
}

int count_elements(const pugi::xml_node& node, const char* xpath) {
  return static_cast<int>(node.select_nodes(xpath).size());
}

// ---------------------------------------------------------------------------------
// Every body, joint, coordinate and muscle of the four OpenSim models.

void expect_complete(const std::string& file) {
  const std::string path = osim_dir() + "/" + file;
  const OsimImport imported = import_osim(path);
  const Model& m = imported.loaded.model;
  Reference ref(path);
  const pugi::xml_node model = ref.model();

  EXPECT_EQ(m.segments.front().name, "ground");
  int bodies = 0;
  for (pugi::xpath_node b : model.select_nodes("BodySet/objects/Body")) {
    EXPECT_GE(m.find_segment(b.node().attribute("name").as_string()), 0)
        << b.node().attribute("name").as_string();
    ++bodies;
  }
  const bool has_ground = model.child("Ground");
  // Offset frames add massless segments only where they cannot be folded.
  EXPECT_GE(static_cast<int>(m.segments.size()), bodies + (has_ground ? 1 : 0));

  int joints = 0;
  for (pugi::xpath_node j :
       model.select_nodes("JointSet/objects/* | BodySet/objects/Body/Joint/*")) {
    EXPECT_GE(m.find_joint(j.node().attribute("name").as_string()), 0)
        << j.node().attribute("name").as_string();
    ++joints;
  }
  EXPECT_GT(joints, 0);
  EXPECT_EQ(static_cast<int>(m.joints.size()), joints) << "no offset joints were needed";

  const int coordinates = count_elements(model, ".//Coordinate");
  EXPECT_EQ(static_cast<int>(m.coordinates.size()), coordinates);
  for (const auto& [name, node] : ref.coordinates()) {
    const int c = m.find_coordinate(name);
    ASSERT_GE(c, 0) << name;
    const auto r = numbers(node.child("range"));
    EXPECT_EQ(m.coordinates[c].range_min, r.at(0));
    EXPECT_EQ(m.coordinates[c].range_max, r.at(1));
    EXPECT_EQ(m.coordinates[c].default_value, numbers(node.child("default_value")).at(0));
    EXPECT_EQ(m.coordinates[c].clamped, trimmed(node.child("clamped")) == "true") << name;
  }

  const auto muscles = ref.muscles();
  EXPECT_EQ(m.muscles.size(), muscles.size());
  for (const pugi::xml_node& x : muscles) {
    const int i = m.find_muscle(x.attribute("name").as_string());
    ASSERT_GE(i, 0) << x.attribute("name").as_string();
    const Muscle& muscle = m.muscles[i];
    EXPECT_EQ(*muscle.parameter(MuscleParameter::MaxForce),
              numbers(x.child("max_isometric_force")).at(0));
    EXPECT_EQ(*muscle.parameter(MuscleParameter::OptimalFiberLength),
              numbers(x.child("optimal_fiber_length")).at(0));
    EXPECT_EQ(*muscle.parameter(MuscleParameter::TendonSlackLength),
              numbers(x.child("tendon_slack_length")).at(0));
    EXPECT_EQ(*muscle.parameter(MuscleParameter::PennationAngle),
              numbers(x.child("pennation_angle_at_optimal")).at(0));
    EXPECT_EQ(muscle.points.size(), x.select_nodes("GeometryPath/PathPointSet/objects/*").size());
    EXPECT_TRUE(muscle.curve(MuscleCurve::ActiveForceLength).has_value());
    EXPECT_TRUE(muscle.curve(MuscleCurve::TendonForceLength).has_value());
  }

  int markers = 0;
  for (const Segment& s : m.segments) markers += static_cast<int>(s.markers.size());
  EXPECT_EQ(markers, count_elements(model, "MarkerSet/objects/Marker"));

  int wraps = count_elements(model, ".//WrapObjectSet/objects/*");
  EXPECT_EQ(static_cast<int>(m.wrap_objects.size()), wraps);
  std::size_t path_wraps = 0;
  for (const Muscle& muscle : m.muscles) path_wraps += muscle.wraps.size();
  EXPECT_EQ(path_wraps, model.select_nodes(".//PathWrapSet/objects/*").size());

  // The walk from ground reaches every segment.
  EXPECT_NO_THROW(State state(m));
}

TEST(OsimImport, Gait2392SimbodyHasEveryBodyJointCoordinateAndMuscle) {
  SKIP_WITHOUT_OSIM_DATA();
  expect_complete("gait2392_simbody.osim");
  const Model m = read_osim(osim_dir() + "/gait2392_simbody.osim").model;
  EXPECT_EQ(m.coordinates.size(), 23u);
  EXPECT_EQ(m.muscles.size(), 92u);
  EXPECT_EQ(m.coordinates[m.find_coordinate("knee_angle_r")].kind, CoordinateKind::Rotational);
  EXPECT_EQ(m.coordinates[m.find_coordinate("pelvis_ty")].kind, CoordinateKind::Translational);
  EXPECT_GE(m.find_group("R_hip_flex"), 0);
}

TEST(OsimImport, Gait2392Thelen2003HasEveryBodyJointCoordinateAndMuscle) {
  SKIP_WITHOUT_OSIM_DATA();
  expect_complete("gait2392_thelen2003muscle.osim");
  const Model m = read_osim(osim_dir() + "/gait2392_thelen2003muscle.osim").model;
  // 4.x infers the motion type from the axes that use a coordinate.
  EXPECT_EQ(m.coordinates[m.find_coordinate("pelvis_tx")].kind, CoordinateKind::Translational);
  EXPECT_EQ(m.coordinates[m.find_coordinate("hip_flexion_r")].kind, CoordinateKind::Rotational);
  // The knee's translations are functions of its angle, which stays rotational.
  EXPECT_EQ(m.coordinates[m.find_coordinate("knee_angle_r")].kind, CoordinateKind::Rotational);
  int translational = 0;
  for (const Coordinate& c : m.coordinates) {
    translational += c.kind == CoordinateKind::Translational ? 1 : 0;
  }
  EXPECT_EQ(translational, 3) << "pelvis_tx, pelvis_ty, pelvis_tz";
  // The same as the 3.x file says in its motion_type elements.
  const Model old = read_osim(osim_dir() + "/gait2392_simbody.osim").model;
  for (const Coordinate& c : old.coordinates) {
    EXPECT_EQ(m.coordinates[m.find_coordinate(c.name)].kind, c.kind) << c.name;
  }
}

TEST(OsimImport, Leg6Dof9MuscHasEveryBodyJointCoordinateAndMuscle) {
  SKIP_WITHOUT_OSIM_DATA();
  expect_complete("leg6dof9musc.osim");
  const LoadedModel loaded = read_osim(osim_dir() + "/leg6dof9musc.osim");
  bool constraint_warned = false;
  for (const std::string& w : loaded.warnings) {
    if (w.find("knee_angle_pat_r follows knee_angle_r exactly") != std::string::npos &&
        w.find(":1142: warning:") != std::string::npos) {
      constraint_warned = true;
    }
  }
  EXPECT_TRUE(constraint_warned) << "the coupler constraint (line 1142) is reported";
  // The patella follows the knee: the functions of knee_angle_pat_r are of knee_angle_r.
  const Model& m = loaded.model;
  const Joint& patella = m.joints[m.find_joint("tib_pat_r")];
  ASSERT_EQ(patella.dofs[kR1].terms.size(), 1u);
  EXPECT_EQ(patella.dofs[kR1].terms[0].coordinate, m.find_coordinate("knee_angle_r"));
}

TEST(OsimImport, Arm26HasEveryBodyJointCoordinateAndMuscleAndItsWrapObjects) {
  SKIP_WITHOUT_OSIM_DATA();
  expect_complete("arm26.osim");
  const OsimImport imported = import_osim(osim_dir() + "/arm26.osim");
  const Model& wrapped = imported.loaded.model;
  ASSERT_EQ(wrapped.wrap_objects.size(), 4u);
  const int tri_index = wrapped.find_wrap_object("TRI");
  ASSERT_GE(tri_index, 0);
  const WrapObject& tri = wrapped.wrap_objects[tri_index];
  EXPECT_EQ(tri.shape, WrapShape::Cylinder);
  EXPECT_EQ(wrapped.segments[tri.segment].name, "r_humerus");
  EXPECT_EQ(tri.radius, 0.016);
  EXPECT_EQ(tri.length, 0.05);
  EXPECT_FALSE(tri.quadrant.constrained());
  const WrapObject& hh = wrapped.wrap_objects[wrapped.find_wrap_object("TRIlonghh")];
  EXPECT_EQ(hh.shape, WrapShape::Ellipsoid);
  EXPECT_EQ(hh.dimensions, Eigen::Vector3d(0.035, 0.02, 0.02));
  EXPECT_EQ(hh.quadrant, (WrapQuadrant{2, +1}));
  // TRIlong wraps over TRI, TRIlonghh and TRIlongglen, in that order; BIClong over
  // BIClonghh between its second and third points.
  const Muscle& trilong = wrapped.muscles[wrapped.find_muscle("TRIlong")];
  ASSERT_EQ(trilong.wraps.size(), 3u);
  EXPECT_EQ(trilong.wraps[0].object, tri_index);
  EXPECT_EQ(trilong.wraps[2].object, wrapped.find_wrap_object("TRIlongglen"));
  const Muscle& biclong = wrapped.muscles[wrapped.find_muscle("BIClong")];
  ASSERT_EQ(biclong.wraps.size(), 1u);
  EXPECT_EQ(biclong.wraps[0].first, 2);
  EXPECT_EQ(biclong.wraps[0].last, 3);
  EXPECT_EQ(biclong.wraps[0].method, WrapMethod::Hybrid);
  for (const std::string& w : imported.loaded.warnings) {
    EXPECT_EQ(w.find("not yet used"), std::string::npos) << w;
  }
  // Markers on their bodies.
  const Model& m = imported.loaded.model;
  const Segment& base = m.segments[m.find_segment("base")];
  ASSERT_FALSE(base.markers.empty());
  EXPECT_EQ(base.markers[0].name, "r_acromion");
  EXPECT_DOUBLE_EQ(base.markers[0].position.y(), 0.04);
}

// ---------------------------------------------------------------------------------
// Kinematics and muscle-tendon lengths against the reference.

void expect_bodies_match(const Model& m, const Reference& ref,
                         const std::map<std::string, double>& q, const State& state) {
  for (pugi::xpath_node b : ref.model().select_nodes("BodySet/objects/Body")) {
    const std::string name = b.node().attribute("name").as_string();
    if (name == "ground") continue;
    const Eigen::Isometry3d expected = ref.body_in_ground(name, q);
    const RigidTransform& got = state.segment_to_root[m.find_segment(name)];
    EXPECT_LT((got.rotation - expected.linear()).cwiseAbs().maxCoeff(), 1e-12) << name;
    EXPECT_LT((got.translation - expected.translation()).cwiseAbs().maxCoeff(), 1e-12) << name;
  }
}

void expect_lengths_match(const std::string& file, bool right_leg_only, int poses) {
  const std::string path = osim_dir() + "/" + file;
  const Model m = read_osim(path).model;
  const Reference ref(path);
  std::mt19937 rng(2392);
  State state(m);
  int compared = 0;
  for (int pose = 0; pose < poses; ++pose) {
    const auto q = random_pose(ref, rng);
    set_pose(m, q, state);
    expect_bodies_match(m, ref, q, state);
    for (const pugi::xml_node& x : ref.muscles()) {
      const std::string name = x.attribute("name").as_string();
      if (right_leg_only && name.substr(name.size() - 2) != "_r") continue;
      const double expected = ref.muscle_length(x, q);
      const double got = muscle_tendon_length(m, m.find_muscle(name), state);
      EXPECT_NEAR(got, expected, 1e-9) << name << " at pose " << pose;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
}

TEST(OsimImport, Gait2392SimbodyRightLegLengthsMatchTheReference) {
  SKIP_WITHOUT_OSIM_DATA();
  expect_lengths_match("gait2392_simbody.osim", true, 20);
}

TEST(OsimImport, Gait2392Thelen2003RightLegLengthsMatchTheReference) {
  SKIP_WITHOUT_OSIM_DATA();
  expect_lengths_match("gait2392_thelen2003muscle.osim", true, 20);
}

TEST(OsimImport, Leg6Dof9MuscAndArm26LengthsMatchTheReference) {
  SKIP_WITHOUT_OSIM_DATA();
  expect_lengths_match("leg6dof9musc.osim", false, 20);
  expect_lengths_match("arm26.osim", false, 20);
}

// Moment arms are -dL/dq (engine against central differences of the engine's length).
TEST(OsimImport, Gait2392MomentArmsAreMinusDLengthDq) {
  SKIP_WITHOUT_OSIM_DATA();
  const std::string path = osim_dir() + "/gait2392_simbody.osim";
  const Model m = read_osim(path).model;
  const Reference ref(path);
  std::mt19937 rng(17);
  State state(m);
  State probe(m);
  const double h = 1e-6;
  int checked = 0;
  for (int pose = 0; pose < 5; ++pose) {
    const auto q = random_pose(ref, rng);
    set_pose(m, q, state);
    update_velocities(m, state);
    for (int i = 0; i < static_cast<int>(m.muscles.size()); ++i) {
      const std::string& name = m.muscles[i].name;
      if (name.substr(name.size() - 2) != "_r") continue;
      for (int c = 0; c < static_cast<int>(m.coordinates.size()); ++c) {
        // Not where a conditional point switches within the step.
        bool near_switch = false;
        for (const PathPoint& p : m.muscles[i].points) {
          for (const CoordinateRange& r : p.ranges) {
            if (r.coordinate == c &&
                (std::abs(state.q[c] - r.min) < 1e-4 || std::abs(state.q[c] - r.max) < 1e-4)) {
              near_switch = true;
            }
          }
        }
        if (near_switch) continue;
        probe.q = state.q;
        probe.q[c] += h;
        update_kinematics(m, probe);
        const double plus = muscle_tendon_length(m, i, probe);
        probe.q[c] -= 2 * h;
        update_kinematics(m, probe);
        const double minus = muscle_tendon_length(m, i, probe);
        EXPECT_NEAR(moment_arm(m, i, c, state), -(plus - minus) / (2 * h), 1e-6)
            << name << " about " << m.coordinates[c].name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

// ---------------------------------------------------------------------------------
// Frames, joint types and functions, on small files written here.

struct TempFile {
  fs::path dir;
  fs::path path;
  TempFile(const std::string& name, const std::string& text) {
    dir = test::fresh_test_dir("osim");
    path = dir / name;
    std::ofstream(path) << text;
  }
  ~TempFile() { fs::remove_all(dir); }
};

std::string coordinate_xml(const std::string& name, double lo, double hi) {
  return "<Coordinate name=\"" + name + "\"><default_value>0.1</default_value><range>" +
         std::to_string(lo) + " " + std::to_string(hi) +
         "</range><clamped>false</clamped><locked>false</locked></Coordinate>";
}

std::string offset(const std::string& name, const std::string& parent, const std::string& t,
                   const std::string& o) {
  return "<PhysicalOffsetFrame name=\"" + name + "\"><socket_parent>" + parent +
         "</socket_parent><translation>" + t + "</translation><orientation>" + o +
         "</orientation></PhysicalOffsetFrame>";
}

std::string axis(const std::string& name, const std::string& coordinate, const std::string& a,
                 const std::string& function) {
  return "<TransformAxis name=\"" + name + "\"><coordinates>" + coordinate +
         "</coordinates><axis>" + a + "</axis>" + function + "</TransformAxis>";
}

const std::string kIdentity =
    "<LinearFunction name=\"function\"><coefficients>1 0</coefficients></LinearFunction>";
const std::string kZero = "<Constant name=\"function\"><value>0</value></Constant>";

std::string body(const std::string& name, const std::string& extra = "") {
  return "<Body name=\"" + name + "\"><mass>1</mass>" + extra + "</Body>";
}

// A chain ground - a - b - c - d exercising what the shipped models do not: rotated
// parent frames, child frames off the body, translation axes that are not x, y or z,
// MultiplierFunction, PiecewiseLinearFunction, PolynomialFunction, PinJoint, BallJoint.
std::string frames_model(const std::string& extra_model = "", const std::string& body_a = "") {
  const std::string custom =
      "<CustomJoint name=\"j1\"><socket_parent_frame>ground_offset</socket_parent_frame>"
      "<socket_child_frame>a_offset</socket_child_frame><coordinates>" +
      coordinate_xml("q1", -1.2, 1.3) + coordinate_xml("q2", -0.5, 0.7) + "</coordinates><frames>" +
      offset("ground_offset", "/ground", "0.1 0.2 -0.3", "0.3 -0.2 0.5") +
      offset("a_offset", "/bodyset/a", "0.05 -0.02 0.01", "-0.1 0.25 0.4") +
      "</frames><SpatialTransform>" + axis("rotation1", "q1", "0 0 1", kIdentity) +
      axis("rotation2", "q2", "1 1 0",
           "<MultiplierFunction name=\"function\"><function><SimmSpline><x>-1 0 0.5 1</x>"
           "<y>-0.4 0.1 0.3 0.2</y></SimmSpline></function><scale>-1.5</scale>"
           "</MultiplierFunction>") +
      axis("rotation3", "", "0 1 0", "<Constant name=\"function\"><value>0.2</value></Constant>") +
      axis("translation1", "q2", "1 0 0.5",
           "<PiecewiseLinearFunction name=\"function\"><x>-0.5 0 0.7</x><y>0.01 -0.02 0.05</y>"
           "</PiecewiseLinearFunction>") +
      axis("translation2", "q1", "0 1 0",
           "<PolynomialFunction name=\"function\"><coefficients>0.03 -0.4</coefficients>"
           "</PolynomialFunction>") +
      axis("translation3", "", "0 0 1", kZero) + "</SpatialTransform></CustomJoint>";
  const std::string pin =
      "<PinJoint name=\"j2\"><socket_parent_frame>a_offset</socket_parent_frame>"
      "<socket_child_frame>b_offset</socket_child_frame><coordinates>" +
      coordinate_xml("q3", -2, 2) + "</coordinates><frames>" +
      offset("a_offset", "/bodyset/a", "0 -0.4 0", "0 0 0") +
      offset("b_offset", "/bodyset/b", "0 0 0", "0 0 0") + "</frames></PinJoint>";
  const std::string ball =
      "<BallJoint name=\"j3\"><socket_parent_frame>b_offset</socket_parent_frame>"
      "<socket_child_frame>c_offset</socket_child_frame><coordinates>" +
      coordinate_xml("q4", -1, 1) + coordinate_xml("q5", -1, 1) + coordinate_xml("q6", -1, 1) +
      "</coordinates><frames>" + offset("b_offset", "/bodyset/b", "0.02 -0.3 0", "0 0 0.7") +
      offset("c_offset", "/bodyset/c", "0 0.1 0", "0 0 0") + "</frames></BallJoint>";
  const std::string weld =
      "<WeldJoint name=\"j4\"><socket_parent_frame>c_offset</socket_parent_frame>"
      "<socket_child_frame>d_offset</socket_child_frame><frames>" +
      offset("c_offset", "/bodyset/c", "0.1 0 0", "0.2 0.3 -0.4") +
      offset("d_offset", "/bodyset/d", "0 0.05 0", "0.5 0 0") + "</frames></WeldJoint>";
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<Model name=\"frames\">\n"
         "<Ground name=\"ground\"/>\n<BodySet><objects>\n" +
         body("a", body_a) + "\n" + body("b") + body("c") + body("d") +
         "\n</objects></BodySet>\n<JointSet><objects>\n" + custom + "\n" + pin + "\n" + ball +
         "\n" + weld + "\n</objects></JointSet>\n" + extra_model + "</Model>\n</OpenSimDocument>\n";
}

TEST(OsimImport, OffsetFramesJointTypesAndFunctionsConvertExactly) {
  const TempFile file("frames.osim", frames_model());
  const LoadedModel loaded = read_osim(file.path.string());
  const Model& m = loaded.model;
  // j1's rotated parent frame and off-body child frame need a segment each; j3's
  // rotated parent frame one; j4 is one joint of constants.
  EXPECT_GE(m.find_segment("j1_parent_offset"), 0);
  EXPECT_GE(m.find_segment("j1_child_offset"), 0);
  EXPECT_GE(m.find_segment("j3_parent_offset"), 0);
  EXPECT_GE(m.find_segment("j3_child_offset"), 0);
  EXPECT_LT(m.find_segment("j2_parent_offset"), 0) << "a frame without rotation folds";
  EXPECT_EQ(m.joints.size(), 4u + 4u);
  const Reference ref(file.path.string());
  std::mt19937 rng(5);
  State state(m);
  for (int pose = 0; pose < 50; ++pose) {
    const auto q = random_pose(ref, rng);
    set_pose(m, q, state);
    expect_bodies_match(m, ref, q, state);
  }
}

// OpenSim applies the rotations, then the translations in the parent frame: the
// same transform as a SIMM joint with order `t r1 r2 r3` (translation first).
TEST(OsimImport, SpatialTransformIsSimmOrderTranslationThenRotations) {
  const TempFile file("frames.osim", frames_model());
  const Model m = read_osim(file.path.string()).model;
  const Joint& j1 = m.joints[m.find_joint("j1")];
  EXPECT_EQ(j1.order[0], JointStep::Translation);
  EXPECT_EQ(j1.order[1], JointStep::Rotation1);
  EXPECT_EQ(j1.order[3], JointStep::Rotation3);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State state(m);
  for (int pose = 0; pose < 20; ++pose) {
    for (double& v : state.q) v = 0.5 * u(rng);
    update_kinematics(m, state);
    const RigidTransform x = joint_transform(m, j1, state);
    // From scratch: R = R1 R2 R3 about the (normalized) axes; p = sum t_i a_i.
    const double q1 = state.q[m.find_coordinate("q1")], q2 = state.q[m.find_coordinate("q2")];
    const ScalarFunction spline(FunctionKind::NaturalCubicSpline, {-1, 0, 0.5, 1},
                                {-0.4, 0.1, 0.3, 0.2});
    const Eigen::Matrix3d r =
        (Eigen::AngleAxisd(q1, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-1.5 * spline.value(q2), Eigen::Vector3d(1, 1, 0).normalized()) *
         Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
    const double pl = q2 < 0 ? 0.01 + (q2 + 0.5) * (-0.03 / 0.5) : -0.02 + q2 * (0.07 / 0.7);
    const Eigen::Vector3d p =
        pl * Eigen::Vector3d(1, 0, 0.5).normalized() + (0.03 * q1 - 0.4) * Eigen::Vector3d::UnitY();
    EXPECT_LT((x.rotation - r).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((x.translation - p).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(OsimImport, ThelenCurvesAreSampledFromTheFilesParameters) {
  osim::ThelenParameters p;
  p.fmax_tendon_strain = 0.033;
  p.fmax_muscle_strain = 0.6;
  p.kshape_active = 0.5;
  p.kshape_passive = 4.0;
  p.af = 0.3;
  p.flen = 1.8;
  const ScalarFunction active = osim::thelen_active_curve(p);
  const ScalarFunction passive = osim::thelen_passive_curve(p);
  const ScalarFunction tendon = osim::thelen_tendon_curve(p);
  const ScalarFunction fv = osim::thelen_force_velocity_curve(p);
  for (double l = 0.3; l <= 1.9; l += 0.001) {
    EXPECT_NEAR(active.value(l), osim::thelen_active_force_length(p, l), 1e-4) << l;
    EXPECT_NEAR(passive.value(l), osim::thelen_passive_force_length(p, l), 2e-3) << l;
  }
  EXPECT_NEAR(active.value(1.0), 1.0, 1e-12);
  EXPECT_EQ(passive.value(1.0), 0.0);
  EXPECT_NEAR(passive.value(1.6), (std::exp(4.0) - 1) / (std::exp(4.0) - 1), 1e-9);
  for (double e = -0.01; e <= 0.1; e += 0.0005) {
    EXPECT_NEAR(tendon.value(e), osim::thelen_tendon_force_length(p, e), 2e-3) << e;
  }
  // 0.33 F0M at the end of the toe, at the strain Thelen gives; and 1 at FmaxTendonStrain.
  EXPECT_NEAR(tendon.value(p.fmax_tendon_strain), 1.0, 1e-3);
  EXPECT_NEAR(fv.value(0.0), 1.0, 1e-12);
  EXPECT_NEAR(fv.value(-1.0), 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------
// Bad input.

TEST(OsimImport, MalformedXmlIsAParseErrorWithItsLine) {
  const TempFile file("bad.osim",
                      "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n"
                      "<Model name=\"m\">\n<BodySet><objects>\n<Body name=\"a\">\n"
                      "</objects>\n</Model></OpenSimDocument>\n");
  try {
    read_osim(file.path.string());
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, file.path.string());
    EXPECT_EQ(e.where().line, 6);
    EXPECT_NE(e.message().find("malformed XML"), std::string::npos) << e.what();
  }
}

TEST(OsimImport, AnUnknownElementIsAWarningWithItsLine) {
  const TempFile file("unknown.osim", frames_model("<FancyNewSet/>\n"));
  const LoadedModel loaded = read_osim(file.path.string());
  bool found = false;
  for (const std::string& w : loaded.warnings) {
    if (w.find("FancyNewSet") != std::string::npos &&
        w.find(":15: warning:") != std::string::npos) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << "warnings: " << ::testing::PrintToString(loaded.warnings);
}

void expect_error(const std::string& text, const std::string& message, int line) {
  const TempFile file("error.osim", text);
  try {
    read_osim(file.path.string());
    FAIL() << "no error for " << message;
  } catch (const ParseError& e) {
    EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
  }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(OsimImport, AMissingFrameOrBodyIsAClearError) {
  const std::string good = frames_model();
  // The PinJoint (line 10) names a parent frame it does not have.
  expect_error(replaced(good, "<socket_parent_frame>a_offset</socket_parent_frame>",
                        "<socket_parent_frame>nowhere_offset</socket_parent_frame>"),
               "'nowhere_offset' names no frame of the joint and no body", 11);
  // The BallJoint's child frame hangs from a body that does not exist (line 11).
  expect_error(replaced(good, "<socket_parent>/bodyset/c</socket_parent>",
                        "<socket_parent>/bodyset/nobody</socket_parent>"),
               "'/bodyset/nobody' names no frame of the joint and no body", 12);
  // A joint without its child socket.
  expect_error(replaced(good, "<socket_child_frame>b_offset</socket_child_frame>", ""),
               "joint j2 has no <socket_child_frame>", 11);
  // A body no joint holds.
  expect_error(replaced(good, body("d"), body("d") + body("e")),
               "body e is not connected to the model by any joint", 7);
}

TEST(OsimImport, AMissingMeshIsAWarningWithItsLine) {
  const TempFile file(
      "mesh.osim",
      frames_model("",
                   "<attached_geometry>\n<Mesh name=\"m\"><mesh_file>nowhere.vtp</mesh_file>"
                   "</Mesh></attached_geometry>"));
  const LoadedModel loaded = read_osim(file.path.string());
  EXPECT_EQ(loaded.model.segments[loaded.model.find_segment("a")].bone_files,
            std::vector<std::string>{"nowhere.vtp"});
  bool found = false;
  for (const std::string& w : loaded.warnings) {
    if (w.find("nowhere.vtp") != std::string::npos && w.find(":7: warning:") != std::string::npos) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << ::testing::PrintToString(loaded.warnings);
}

TEST(OsimImport, AnUnsupportedFunctionIsRefusedWithItsLine) {
  expect_error(replaced(frames_model(), kZero + "</TransformAxis></SpatialTransform>",
                        "<GCVSpline name=\"function\"/></TransformAxis></SpatialTransform>"),
               "function type <GCVSpline> cannot be expressed", 10);
}

TEST(OsimImport, AMissingFileIsAParseError) {
  EXPECT_THROW(read_osim("/nonexistent/model.osim"), ParseError);
}

}  // namespace
}  // namespace reconsim
