// Wrap objects and bone scale factors in every file format, both ways: SIMM's joint
// file (`beginwrapobject`), its muscle file (`wrapobject` lines), OpenSim's
// WrapObjectSet and PathWrapSet, and a model carried from one format to the other.
// tests/fixtures/wraps holds a model with every shape, every quadrant spelling and
// each way SIMM gives a rotation; the malformed corpus holds the refused inputs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <pugixml.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/OsimWriter.h"
#include "reconsim/io/SegmentSurface.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/model/MusclePath.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

const double kPi = 3.14159265358979323846;
double degrees(double d) {
  return d * kPi / 180.0;
}

std::string fixture_joint_file() {
  return test::fixture_dir() + "/wraps/wraps.jnt";
}

const WrapObject& object(const Model& model, const std::string& name) {
  const int index = model.find_wrap_object(name);
  EXPECT_GE(index, 0) << name;
  static const WrapObject none;
  return index < 0 ? none : model.wrap_objects[index];
}

// R = Rx(a) Ry(b) Rz(c), written out from the three axis rotations.
Eigen::Matrix3d body_xyz(const Eigen::Vector3d& angles) {
  return (Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// Each muscle's muscle-tendon length in `a` and in `b` (muscles and coordinates
// matched by name) at the default pose and `poses` random poses within a's ranges;
// the largest difference.
double largest_length_difference(const Model& a, const Model& b, int poses) {
  State sa(a), sb(b);
  std::mt19937 rng(20261218);
  double largest = 0.0;
  for (int pose = 0; pose <= poses; ++pose) {
    for (int c = 0; c < static_cast<int>(a.coordinates.size()); ++c) {
      const Coordinate& k = a.coordinates[c];
      sa.q[c] = pose == 0 ? k.default_value
                          : std::uniform_real_distribution<double>(k.range_min, k.range_max)(rng);
      const int other = b.find_coordinate(k.name);
      EXPECT_GE(other, 0) << k.name;
      if (other >= 0) sb.q[other] = sa.q[c];
    }
    update_kinematics(a, sa);
    update_kinematics(b, sb);
    for (int m = 0; m < static_cast<int>(a.muscles.size()); ++m) {
      const int n = b.find_muscle(a.muscles[m].name);
      EXPECT_GE(n, 0) << a.muscles[m].name;
      if (n < 0) continue;
      const double la = muscle_tendon_length(a, m, sa);
      const double lb = muscle_tendon_length(b, n, sb);
      EXPECT_TRUE(std::isfinite(la)) << a.muscles[m].name;
      largest = std::max(largest, std::abs(la - lb));
    }
  }
  return largest;
}

class WrapFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_dir("reconsim_wrap_files"); }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// ---- SIMM joint file ----------------------------------------------------------------

TEST_F(WrapFiles, SimmJointFileReadsEveryShapeWithItsSizesAndPlace) {
  const LoadedModel loaded = load_model(fixture_joint_file());
  const Model& m = loaded.model;
  ASSERT_EQ(m.wrap_objects.size(), 17u);

  const WrapObject& condyles = object(m, "condyles");
  EXPECT_EQ(condyles.shape, WrapShape::Cylinder);
  EXPECT_EQ(condyles.segment, m.find_segment("femur"));
  EXPECT_EQ(condyles.radius, 0.025);
  EXPECT_EQ(condyles.length, 0.08);
  EXPECT_EQ(condyles.translation, Eigen::Vector3d(0.0, -0.39, 0.0));
  // Degrees in the file, radians in the model.
  EXPECT_DOUBLE_EQ(condyles.xyz_body_rotation.y(), kPi / 2);
  EXPECT_EQ(condyles.xyz_body_rotation.x(), 0.0);
  EXPECT_EQ(condyles.xyz_body_rotation.z(), 0.0);
  EXPECT_EQ(condyles.quadrant, (WrapQuadrant{0, -1}));
  EXPECT_TRUE(condyles.active);
  EXPECT_EQ(condyles.method, WrapMethod::Hybrid);

  const WrapObject& head = object(m, "head");
  EXPECT_EQ(head.shape, WrapShape::Sphere);
  EXPECT_EQ(head.radius, 0.03);
  EXPECT_FALSE(head.quadrant.constrained());

  const WrapObject& trochanter = object(m, "trochanter");
  EXPECT_EQ(trochanter.shape, WrapShape::Ellipsoid);
  EXPECT_EQ(trochanter.dimensions, Eigen::Vector3d(0.03, 0.02, 0.025));
  EXPECT_EQ(trochanter.method, WrapMethod::Midpoint);
  EXPECT_FALSE(trochanter.visible);
  EXPECT_EQ(trochanter.quadrant, (WrapQuadrant{1, 1}));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(trochanter.xyz_body_rotation[i], degrees(Eigen::Vector3d(10, -20, 30)[i]), 1e-15);
  }

  const WrapObject& ring = object(m, "tendon_ring");
  EXPECT_EQ(ring.shape, WrapShape::Torus);
  EXPECT_EQ(ring.segment, m.find_segment("tibia"));
  EXPECT_EQ(ring.inner_radius, 0.01);
  EXPECT_EQ(ring.outer_radius, 0.04);
  EXPECT_EQ(ring.translation, Eigen::Vector3d(0.01, -0.2, 0.0));  // `translate`
  EXPECT_EQ(ring.quadrant, (WrapQuadrant{2, -1}));

  EXPECT_FALSE(object(m, "q_x").active);
  EXPECT_TRUE(object(m, "q_y").active);
}

TEST_F(WrapFiles, EveryQuadrantSpellingReadsAsItsAxisAndSign) {
  const Model m = load_model(fixture_joint_file()).model;
  const std::map<std::string, WrapQuadrant> expected = {
      {"q_none", {0, 0}},      {"q_all", {0, 0}},    {"q_default", {0, 0}},  {"head", {0, 0}},
      {"q_x", {0, 1}},         {"q_plus_x", {0, 1}}, {"q_X", {0, 1}},        {"q_minus_X", {0, -1}},
      {"condyles", {0, -1}},   {"q_y", {1, 1}},      {"trochanter", {1, 1}}, {"q_minus_y", {1, -1}},
      {"q_minus_Y", {1, -1}},  {"q_z", {2, 1}},      {"q_Z", {2, 1}},        {"q_minus_Z", {2, -1}},
      {"tendon_ring", {2, -1}}};
  EXPECT_EQ(expected.size(), m.wrap_objects.size());
  for (const auto& [name, quadrant] : expected) {
    const WrapQuadrant& q = object(m, name).quadrant;
    EXPECT_EQ(q.sign, quadrant.sign) << name;
    if (quadrant.sign != 0) {
      EXPECT_EQ(q.axis, quadrant.axis) << name;
    }
  }
}

TEST_F(WrapFiles, SpaceFixedAndAxisAngleRotationsBecomeTheSameBodyFixedRotation) {
  const Model m = load_model(fixture_joint_file()).model;
  // xyz_space_rotation 30 40 50: about the fixed x, then y, then z.
  const Eigen::Matrix3d space = (Eigen::AngleAxisd(degrees(50), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(degrees(40), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(degrees(30), Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  EXPECT_LT((body_xyz(object(m, "q_none").xyz_body_rotation) - space).norm(), 1e-15);
  // Not the same as the body-fixed angles 30 40 50.
  EXPECT_GT((body_xyz(Eigen::Vector3d(degrees(30), degrees(40), degrees(50))) - space).norm(), 0.1);
  // rotationaxis 0 0 2 (normalised) with rotationangle 45.
  const Eigen::Matrix3d axis_angle =
      Eigen::AngleAxisd(degrees(45), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((body_xyz(object(m, "tendon_ring").xyz_body_rotation) - axis_angle).norm(), 1e-15);
}

// ---- SIMM muscle file ---------------------------------------------------------------

TEST_F(WrapFiles, MuscleWrapsKeepTheirOrderMethodAndRange) {
  const Model m = load_model(fixture_joint_file()).model;
  auto wraps_of = [&](const std::string& muscle) {
    const int index = m.find_muscle(muscle);
    EXPECT_GE(index, 0) << muscle;
    return index < 0 ? std::vector<MuscleWrap>{} : m.muscles[index].wraps;
  };
  const int condyles = m.find_wrap_object("condyles");
  const std::vector<MuscleWrap> vasti = wraps_of("vasti");
  ASSERT_EQ(vasti.size(), 1u);
  EXPECT_EQ(vasti[0], (MuscleWrap{condyles, WrapMethod::Hybrid, -1, -1}));

  const std::vector<MuscleWrap> hamstring = wraps_of("hamstring");
  ASSERT_EQ(hamstring.size(), 3u);
  EXPECT_EQ(hamstring[0], (MuscleWrap{m.find_wrap_object("head"), WrapMethod::Axial, -1, -1}));
  // No method named: the object's wrapmethod (midpoint).
  EXPECT_EQ(hamstring[1],
            (MuscleWrap{m.find_wrap_object("trochanter"), WrapMethod::Midpoint, 1, 2}));
  EXPECT_EQ(hamstring[2], (MuscleWrap{condyles, WrapMethod::Hybrid, 2, -1}));

  const std::vector<MuscleWrap> gastroc = wraps_of("gastroc");
  ASSERT_EQ(gastroc.size(), 1u);
  EXPECT_EQ(gastroc[0],
            (MuscleWrap{m.find_wrap_object("tendon_ring"), WrapMethod::Midpoint, -1, 3}));
}

// ---- SIMM to SIMM ---------------------------------------------------------------------

TEST_F(WrapFiles, SimmToSimmKeepsEveryWrapBitForBitAndEveryLength) {
  const Model original = load_model(fixture_joint_file()).model;
  const SavedFiles saved = save_model(original, dir_.string(), "again");
  const Model again = load_model(saved.joint_file).model;
  EXPECT_EQ(joined(compare_models(original, again)), "");
  for (std::size_t w = 0; w < original.wrap_objects.size(); ++w) {
    EXPECT_TRUE(original.wrap_objects[w] == again.wrap_objects[w]) << original.wrap_objects[w].name;
  }
  for (std::size_t m = 0; m < original.muscles.size(); ++m) {
    EXPECT_EQ(original.muscles[m].wraps, again.muscles[m].wraps) << original.muscles[m].name;
  }
  EXPECT_LE(largest_length_difference(original, again, 20), 1e-12);
  // And written again, the same bytes.
  std::ostringstream first, second;
  write_joint_file(original, first);
  write_joint_file(again, second);
  EXPECT_EQ(first.str(), second.str());
}

TEST_F(WrapFiles, TheSimmWriterSpellsWrapsAsSimmReadsThem) {
  const Model m = load_model(fixture_joint_file()).model;
  std::ostringstream joints, muscles;
  write_joint_file(m, joints);
  write_muscle_file(m, muscles);
  const std::string j = joints.str();
  EXPECT_NE(j.find("beginwrapobject condyles\nwraptype cylinder\nsegment femur\nradius 0.025\n"
                   "height 0.08\nquadrant -x\nwrapmethod hybrid\nactive yes\n"
                   "translation 0 -0.39 0\nxyz_body_rotation 0 90 0\nendwrapobject\n"),
            std::string::npos)
      << j;
  // SIMM knows no "all": the unconstrained quadrant is "none".
  EXPECT_NE(j.find("beginwrapobject q_all\nwraptype sphere\nsegment tibia\nradius 0.01\n"
                   "quadrant none\n"),
            std::string::npos);
  EXPECT_NE(j.find("radius 0.03 0.02 0.025\n"), std::string::npos);
  EXPECT_NE(j.find("radius 0.01 0.04\n"), std::string::npos);
  EXPECT_NE(j.find("visible no\n"), std::string::npos);
  const std::string msl = muscles.str();
  EXPECT_NE(msl.find("wrapobject head axial range -1 -1\n"
                     "wrapobject trochanter midpoint range 1 2\n"
                     "wrapobject condyles hybrid range 2 -1\n"),
            std::string::npos)
      << msl;
}

// ---- OpenSim writer ---------------------------------------------------------------------

TEST_F(WrapFiles, OsimWriterPutsWrapObjectsOnTheirBodiesAndPathWrapsOnTheirMuscles) {
  const Model m = load_model(fixture_joint_file()).model;
  std::ostringstream text;
  write_osim(m, text);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(text.str().c_str()));
  const pugi::xml_node model = doc.child("OpenSimDocument").child("Model");
  std::map<std::string, pugi::xml_node> objects;  // name -> element
  std::map<std::string, std::string> body_of;
  for (pugi::xml_node body : model.child("BodySet").child("objects").children("Body")) {
    for (pugi::xml_node w : body.child("WrapObjectSet").child("objects").children()) {
      objects[w.attribute("name").as_string()] = w;
      body_of[w.attribute("name").as_string()] = body.attribute("name").as_string();
    }
  }
  ASSERT_EQ(objects.size(), m.wrap_objects.size());
  EXPECT_EQ(body_of["condyles"], "femur");
  EXPECT_EQ(body_of["tendon_ring"], "tibia");
  const pugi::xml_node condyles = objects["condyles"];
  EXPECT_STREQ(condyles.name(), "WrapCylinder");
  EXPECT_STREQ(condyles.child_value("radius"), "0.025");
  EXPECT_STREQ(condyles.child_value("length"), "0.08");
  EXPECT_STREQ(condyles.child_value("quadrant"), "-x");
  EXPECT_STREQ(condyles.child_value("active"), "true");
  // Radians in OpenSim's file.
  std::istringstream rotation(condyles.child_value("xyz_body_rotation"));
  double a = -1, b = -1, c = -1;
  rotation >> a >> b >> c;
  EXPECT_EQ(a, 0.0);
  EXPECT_DOUBLE_EQ(b, kPi / 2);
  EXPECT_EQ(c, 0.0);
  EXPECT_STREQ(objects["head"].name(), "WrapSphere");
  EXPECT_STREQ(objects["head"].child_value("quadrant"), "all");
  EXPECT_STREQ(objects["trochanter"].name(), "WrapEllipsoid");
  EXPECT_STREQ(objects["trochanter"].child_value("dimensions"), "0.03 0.02 0.025");
  EXPECT_STREQ(objects["tendon_ring"].name(), "WrapTorus");
  EXPECT_STREQ(objects["tendon_ring"].child_value("inner_radius"), "0.01");
  EXPECT_STREQ(objects["tendon_ring"].child_value("outer_radius"), "0.04");
  EXPECT_STREQ(objects["q_x"].child_value("active"), "false");

  std::map<std::string, std::vector<std::string>> wraps;  // muscle -> "object method range"
  for (pugi::xml_node muscle : model.child("ForceSet").child("objects").children()) {
    for (pugi::xml_node w :
         muscle.child("GeometryPath").child("PathWrapSet").child("objects").children("PathWrap")) {
      wraps[muscle.attribute("name").as_string()].push_back(
          std::string(w.child_value("wrap_object")) + " " + w.child_value("method") + " " +
          w.child_value("range"));
    }
  }
  EXPECT_EQ(wraps["vasti"], std::vector<std::string>{"condyles hybrid -1 -1"});
  EXPECT_EQ(wraps["hamstring"],
            (std::vector<std::string>{"head axial -1 -1", "trochanter midpoint 1 2",
                                      "condyles hybrid 2 -1"}));
  EXPECT_EQ(wraps["gastroc"], std::vector<std::string>{"tendon_ring midpoint -1 3"});
}

// ---- round trips through OpenSim's format ------------------------------------------------

// What a wrap round trip through .osim keeps: everything but the SIMM-only wrapmethod
// of an object and its visibility (OpenSim's files hold neither).
CompareOptions through_osim() {
  CompareOptions options;
  options.compare_wrap_display = false;
  return options;
}

// The wrap objects and muscle wraps of a model, as comparable text, for messages.
std::vector<std::string> wrap_differences(const Model& a, const Model& b) {
  std::vector<std::string> wraps;
  for (const std::string& d : compare_models(a, b, through_osim())) {
    if (d.find("wrap") != std::string::npos) wraps.push_back(d);
  }
  return wraps;
}

TEST_F(WrapFiles, SimmToOsimToOsimAndBackToSimmKeepsEveryWrapAndLength) {
  const Model simm = load_model(fixture_joint_file()).model;
  export_osim(simm, path("once.osim"));
  const Model once = load_model(path("once.osim")).model;
  EXPECT_EQ(joined(wrap_differences(simm, once)), "");
  ASSERT_EQ(once.wrap_objects.size(), simm.wrap_objects.size());
  export_osim(once, path("twice.osim"));
  const Model twice = load_model(path("twice.osim")).model;
  EXPECT_EQ(joined(compare_models(once, twice, through_osim())), "");
  const SavedFiles saved = save_model(twice, dir_.string(), "back");
  const Model back = load_model(saved.joint_file).model;
  EXPECT_EQ(joined(wrap_differences(simm, back)), "");
  // Bone scale factors go both ways too.
  EXPECT_EQ(back.segments[back.find_segment("femur")].bone_scale(0),
            Eigen::Vector3d(1.5, 0.5, 2.0));
  EXPECT_LE(largest_length_difference(simm, once, 20), 1e-12);
  EXPECT_LE(largest_length_difference(simm, back, 20), 1e-12);
}

// An OpenSim model: read, written to .osim and read again; written to SIMM's files
// and read again, then to .osim and read again. Every wrap object and muscle wrap is
// kept, and so is every muscle's length.
void check_opensim_round_trips(const std::string& name, std::size_t objects, std::size_t wraps,
                               const fs::path& dir) {
  const std::string file = test::shared_data_dir() + "/opensim-models/" + name;
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent (../shared/data)";
  const Model original = load_model(file).model;
  std::size_t wrap_count = 0;
  for (const Muscle& m : original.muscles) wrap_count += m.wraps.size();
  EXPECT_EQ(original.wrap_objects.size(), objects);
  EXPECT_EQ(wrap_count, wraps);

  export_osim(original, (dir / "osim.osim").string());
  const Model osim = load_model((dir / "osim.osim").string()).model;
  EXPECT_EQ(joined(wrap_differences(original, osim)), "") << "through .osim";
  EXPECT_LE(largest_length_difference(original, osim, 10), 1e-12) << "through .osim";

  const SavedFiles saved = save_model(original, (dir / "simm").string(), "model");
  const Model simm = load_model(saved.joint_file).model;
  EXPECT_EQ(joined(wrap_differences(original, simm)), "") << "through SIMM";
  // SIMM to SIMM: the whole model, exactly.
  const SavedFiles again = save_model(simm, (dir / "simm_again").string(), "model");
  const Model simm_again = load_model(again.joint_file).model;
  EXPECT_EQ(joined(compare_models(simm, simm_again)), "") << "SIMM to SIMM";
  EXPECT_LE(largest_length_difference(simm, simm_again, 10), 1e-12) << "SIMM to SIMM";
  export_osim(simm, (dir / "back.osim").string());
  const Model back = load_model((dir / "back.osim").string()).model;
  EXPECT_EQ(joined(wrap_differences(original, back)), "") << "through SIMM and back";
  EXPECT_LE(largest_length_difference(original, simm, 10), 1e-12) << "through SIMM";
  EXPECT_LE(largest_length_difference(original, back, 10), 1e-12) << "through SIMM and back";
  // The meshes' scale factors survive both ways.
  for (std::size_t s = 0; s < original.segments.size(); ++s) {
    const Segment& a = original.segments[s];
    const int k = back.find_segment(a.name);
    ASSERT_GE(k, 0) << a.name;
    for (std::size_t b = 0; b < a.bone_files.size(); ++b) {
      EXPECT_EQ(a.bone_scale(b), back.segments[k].bone_scale(b))
          << a.name << " " << a.bone_files[b];
    }
  }
}

TEST_F(WrapFiles, Rajagopal2016KeepsItsFortyCylindersAndFortySixPathWrapsEveryWay) {
  check_opensim_round_trips("Rajagopal2016.osim", 40, 46, dir_);
}

TEST_F(WrapFiles, Arm26KeepsItsCylindersEllipsoidsAndSevenPathWrapsEveryWay) {
  check_opensim_round_trips("arm26.osim", 4, 7, dir_);
}

TEST_F(WrapFiles, OpenSimMeshScaleFactorsAreAppliedToTheBones) {
  const std::string file = test::shared_data_dir() + "/opensim-models/Rajagopal2016.osim";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent (../shared/data)";
  const LoadedModel loaded = load_model(file);
  const Model& m = loaded.model;
  const Segment& hand = m.segments[m.find_segment("hand_r")];
  ASSERT_FALSE(hand.bone_files.empty());
  for (std::size_t b = 0; b < hand.bone_files.size(); ++b) {
    EXPECT_EQ(hand.bone_scale(b), Eigen::Vector3d::Constant(0.84999999999999998)) << b;
  }
  EXPECT_EQ(m.segments[m.find_segment("femur_r")].bone_scale(0), Eigen::Vector3d::Ones());
  for (const std::string& warning : loaded.warnings) {
    EXPECT_EQ(warning.find("scale_factors are not applied"), std::string::npos) << warning;
  }
}

// ---- bone scale factors ---------------------------------------------------------------

TEST_F(WrapFiles, ASimmSegmentsScaleScalesItsBonesWhereverTheyAreRead) {
  const LoadedModel loaded = load_model(fixture_joint_file());
  const Model& m = loaded.model;
  const Segment& femur = m.segments[m.find_segment("femur")];
  ASSERT_EQ(femur.bone_files.size(), 1u);
  EXPECT_EQ(femur.bone_scale(0), Eigen::Vector3d(1.5, 0.5, 2.0));
  EXPECT_EQ(m.segments[m.find_segment("tibia")].bone_scale(0), Eigen::Vector3d::Ones());

  const BoneMesh file = read_bone_file(test::fixture_dir() + "/wraps/bones/block.asc");
  const std::vector<BoneMesh> read = read_segment_bones(
      m, m.find_segment("femur"), bone_folders(test::fixture_dir() + "/wraps", m.bone_path));
  ASSERT_EQ(read.size(), 1u);
  ASSERT_EQ(read[0].vertices.size(), file.vertices.size());
  for (std::size_t v = 0; v < file.vertices.size(); ++v) {
    EXPECT_EQ(read[0].vertices[v], file.vertices[v].cwiseProduct(Eigen::Vector3d(1.5, 0.5, 2.0)));
  }
  EXPECT_EQ(read[0].polygons, file.polygons);  // no mirror: the same winding
}

TEST_F(WrapFiles, BoneScalesAreWrittenToSimmAndOpenSimAndAMixedSegmentIsRefusedForSimm) {
  Model m = load_model(fixture_joint_file()).model;
  std::ostringstream joints;
  write_joint_file(m, joints);
  EXPECT_NE(joints.str().find("bone bones/block.asc\nscale 1.5 0.5 2\n"), std::string::npos);

  std::ostringstream osim;
  write_osim(m, osim);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(osim.str().c_str()));
  const pugi::xml_node femur = doc.child("OpenSimDocument")
                                   .child("Model")
                                   .child("BodySet")
                                   .child("objects")
                                   .find_child_by_attribute("Body", "name", "femur");
  EXPECT_STREQ(femur.child("attached_geometry").child("Mesh").child_value("scale_factors"),
               "1.5 0.5 2");

  // SIMM's `scale` is the segment's: two bones scaled differently cannot be written.
  Segment& s = m.segments[m.find_segment("femur")];
  s.bone_files.push_back("bones/other.asc");
  s.bone_scales.push_back(Eigen::Vector3d::Ones());
  std::ostringstream refused;
  EXPECT_THROW(write_joint_file(m, refused), std::invalid_argument);
}

TEST(BoneScale, NormalsFollowAndAMirrorKeepsTheOutsideOut) {
  BoneMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{1, 1, 0}, {0, 0, 1}, {0, 1, 0}};
  mesh.polygons = {{0, 1, 2}};
  BoneMesh stretched = mesh;
  scale_bone_mesh(stretched, Eigen::Vector3d(2, 1, 1));
  EXPECT_EQ(stretched.vertices[1], Eigen::Vector3d(2, 0, 0));
  // A normal transforms by the inverse scale: (1, 1, 0) -> (0.5, 1, 0), renormalised.
  EXPECT_LT((stretched.normals[0] - Eigen::Vector3d(0.5, 1, 0).normalized()).norm(), 1e-15);
  EXPECT_EQ(stretched.polygons, mesh.polygons);
  BoneMesh mirrored = mesh;
  scale_bone_mesh(mirrored, Eigen::Vector3d(1, 1, -1));
  EXPECT_EQ(mirrored.polygons, (std::vector<std::vector<int>>{{2, 1, 0}}));
  BoneMesh same = mesh;
  scale_bone_mesh(same, Eigen::Vector3d::Ones());
  EXPECT_EQ(same, mesh);
}

}  // namespace
}  // namespace reconsim
