// Markers in the joint file (`marker NAME x y z [weight] [fixed|hidden|visible]` in a
// segment block): read, written and read back equal; malformed lines are errors at
// their file and line; and the shipped model has the landmarks its procedures use, on
// their bones.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "common/TestPaths.h"
#include "reconsim/io/JointFileReader.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/ParseError.h"
#include "reconsim/io/Preprocessor.h"
#include "reconsim/io/SegmentSurface.h"
#include "reconsim/model/ModelCompare.h"

namespace reconsim {
namespace {

// Two segments and a joint between them; `segments` replaces the segment blocks.
std::string joint_file(const std::string& segments) {
  return "length_units meters\n" + segments +
         "begingencoord q\nrange -90 90\nendgencoord\n"
         "beginjoint j\nsegments ground thigh\norder t r1 r2 r3\n"
         "axis1 1 0 0\naxis2 0 1 0\naxis3 0 0 1\n"
         "r3 function f(q)\nendjoint\n"
         "beginnaturalcubicspline f\n(-90, -90)\n(90, 90)\nendnaturalcubicspline\n";
}

Model parse(const std::string& text, const std::string& name = "markers.jnt") {
  Preprocessor preprocessor;
  return parse_joint_tokens(preprocessor.tokenize_string(text, name), name).model;
}

const std::string kSegments =
    "beginsegment ground\n"
    "marker origin 0 0 0\n"
    "marker r.asis 0.01 -0.0015 0.1298 2.5 fixed\n"
    "endsegment\n"
    "beginsegment thigh\n"
    "bone bones/thigh\n"
    "marker knee -0.00525 -0.396 0.0 hidden\n"
    "marker thigh_front 0.0611316 -0.334334 -0.0116532 0.5 fixed hidden\n"
    "marker shown 1e-3 -.5 +0.25 visible\n"
    "endsegment\n";

TEST(Markers, AreReadWithTheirWeightsAndFlags) {
  const Model m = parse(joint_file(kSegments));
  ASSERT_EQ(m.segments.size(), 2u);
  const std::vector<Marker>& ground = m.segments[0].markers;
  const std::vector<Marker>& thigh = m.segments[1].markers;
  ASSERT_EQ(ground.size(), 2u);
  ASSERT_EQ(thigh.size(), 3u);
  EXPECT_EQ(ground[0].name, "origin");
  EXPECT_EQ(ground[0].position, Eigen::Vector3d::Zero());
  EXPECT_EQ(ground[0].weight, 1.0);
  EXPECT_FALSE(ground[0].fixed);
  EXPECT_FALSE(ground[0].hidden);
  EXPECT_EQ(ground[1].name, "r.asis");
  EXPECT_EQ(ground[1].position, Eigen::Vector3d(0.01, -0.0015, 0.1298));
  EXPECT_EQ(ground[1].weight, 2.5);
  EXPECT_TRUE(ground[1].fixed);
  EXPECT_FALSE(ground[1].hidden);
  EXPECT_EQ(thigh[0].position, Eigen::Vector3d(-0.00525, -0.396, 0.0));
  EXPECT_EQ(thigh[0].weight, 1.0);
  EXPECT_TRUE(thigh[0].hidden);
  EXPECT_FALSE(thigh[0].fixed);
  EXPECT_EQ(thigh[1].weight, 0.5);
  EXPECT_TRUE(thigh[1].fixed);
  EXPECT_TRUE(thigh[1].hidden);
  EXPECT_EQ(thigh[2].position, Eigen::Vector3d(0.001, -0.5, 0.25));
  EXPECT_FALSE(thigh[2].hidden);
  // A marker line leaves the segment's bones alone.
  EXPECT_EQ(m.segments[1].bone_files, std::vector<std::string>{"bones/thigh"});
}

TEST(Markers, RoundTripThroughTheWriterExactly) {
  Model m = parse(joint_file(kSegments));
  // Numbers that need all 17 digits, and a weight of 0, survive too.
  m.segments[1].markers[2].position = {0.1 + 0.2, -1.0 / 3.0, std::nextafter(0.25, 1.0)};
  m.segments[0].markers[0].weight = 0.0;
  std::ostringstream written;
  write_joint_file(m, written, "");
  const Model again = parse(written.str(), "written.jnt");
  CompareOptions exact;
  EXPECT_EQ(compare_models(m, again, exact), std::vector<std::string>{}) << written.str();
  for (std::size_t s = 0; s < m.segments.size(); ++s) {
    EXPECT_EQ(m.segments[s].markers, again.segments[s].markers) << m.segments[s].name;
  }
  // Written once more: the same text.
  std::ostringstream twice;
  write_joint_file(again, twice, "");
  EXPECT_EQ(written.str(), twice.str());
}

TEST(Markers, TheShippedModelRoundTripsWithItsMarkers) {
  const Model shipped = load_model(test::shipped_model_dir()).model;
  std::ostringstream written;
  write_joint_file(shipped, written, "");
  const Model again = parse(written.str(), "shipped_written.jnt");
  CompareOptions options;
  // The muscles are in the muscle file, which this text does not name.
  Model joints_only = shipped;
  joints_only.muscles.clear();
  joints_only.groups.clear();
  joints_only.default_muscle.reset();
  EXPECT_EQ(compare_models(joints_only, again, options), std::vector<std::string>{});
  std::size_t markers = 0;
  for (const Segment& s : again.segments) markers += s.markers.size();
  EXPECT_GE(markers, 10u);
}

// The ParseError of `text`: its line and message.
ParseError error_of(const std::string& text) {
  try {
    parse(text, "bad_markers.jnt");
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ParseError({}, "");
}

struct BadMarker {
  const char* line;     // the marker line: line 5 of the file
  const char* message;  // a part of the error's message
};

TEST(Markers, MalformedLinesAreErrorsAtTheirLine) {
  const BadMarker cases[] = {
      {"marker a 0.1 0.2", "marker a in segment thigh needs 3 numbers x y z; found 2"},
      {"marker a", "marker a in segment thigh needs 3 numbers x y z; found 0"},
      {"marker a 0.1 zero 0.3", "expected a marker coordinate, found 'zero'"},
      {"marker a 0.1 0.2 nan", "a marker coordinate is not a finite number: 'nan'"},
      {"marker a 0.1 0.2 0.3 fixd",
       "marker a: expected fixed, hidden or visible (or a weight)"
       ", found 'fixd'"},
      {"marker a 0.1 0.2 0.3 fixed 2", "marker a: expected fixed, hidden or visible, found '2'"},
      {"marker a 0.1 0.2 0.3 1 2", "expected fixed, hidden or visible, found '2'"},
      {"marker a 0.1 0.2 0.3 -1", "marker a: the weight must not be negative, found -1"},
      {"marker a 0.1 0.2 0.3 hidden visible", "marker a is both hidden and visible"},
      {"marker", "'marker' needs a marker name"},
      {"marker endsegment", "'marker' needs a marker name, found 'endsegment'"},
  };
  for (const BadMarker& c : cases) {
    SCOPED_TRACE(c.line);
    const std::string text = "beginsegment ground\nendsegment\nbeginsegment thigh\n" +
                             std::string(c.line) + "\nendsegment\n";
    // Line 1 is joint_file()'s length_units, so the marker line is line 5.
    const ParseError e = error_of(joint_file(text));
    EXPECT_EQ(e.where().file, "bad_markers.jnt");
    EXPECT_EQ(e.where().line, 5) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
  }
}

TEST(Markers, ANameIsUsedOnceInTheWholeModel) {
  const std::string text = joint_file(
      "beginsegment ground\nmarker knee 0 0 0\nendsegment\n"
      "beginsegment thigh\nmarker other 0 0 0\nmarker knee 0 -0.4 0\nendsegment\n");
  const ParseError e = error_of(text);
  EXPECT_EQ(e.where().line, 7) << e.what();
  EXPECT_NE(e.message().find("duplicate marker 'knee' (first defined at bad_markers.jnt:3"),
            std::string::npos)
      << e.what();
}

// The landmarks the procedures in scripts/ and the model's README name, each on its
// segment and within the bounding box of that segment's bones.
TEST(Markers, TheShippedModelHasTheProceduresLandmarksOnTheirBones) {
  const LoadedModel loaded = load_model(test::shipped_model_dir());
  const Model& m = loaded.model;
  const std::map<std::string, std::string> expected = {{"r_asis", "pelvis"},
                                                       {"hip_centre", "pelvis"},
                                                       {"acetabular_roof", "pelvis"},
                                                       {"r_sacroiliac", "pelvis"},
                                                       {"femoral_head_centre", "femur"},
                                                       {"greater_trochanter", "femur"},
                                                       {"lesser_trochanter", "femur"},
                                                       {"shaft_proximal", "femur"},
                                                       {"shaft_distal", "femur"},
                                                       {"knee_centre", "femur"}};
  std::map<std::string, std::pair<int, Eigen::Vector3d>> found;
  for (std::size_t s = 0; s < m.segments.size(); ++s) {
    for (const Marker& marker : m.segments[s].markers) {
      found[marker.name] = {static_cast<int>(s), marker.position};
    }
  }
  const std::vector<std::string> folders = bone_folders(test::shipped_model_dir(), m.bone_path);
  for (const auto& [name, segment] : expected) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(found.count(name));
    const auto& [index, position] = found.at(name);
    EXPECT_EQ(m.segments[index].name, segment);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector3d hi = -lo;
    const std::vector<BoneMesh> bones = read_segment_bones(m, index, folders);
    ASSERT_FALSE(bones.empty());
    for (const BoneMesh& bone : bones) {
      for (const Eigen::Vector3d& v : bone.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(position[c], lo[c]) << "axis " << c;
      EXPECT_LE(position[c], hi[c]) << "axis " << c;
    }
  }
  // The values the procedures used as constants before, exactly (their results must not
  // change), and the hip centre where the hip joint puts the femur.
  const auto at = [&](const std::string& name) { return found.at(name).second; };
  EXPECT_EQ(at("acetabular_roof"), Eigen::Vector3d(-0.0707, -0.0400, 0.1010));
  EXPECT_EQ(at("r_sacroiliac"), Eigen::Vector3d(-0.1280, 0.0385, 0.0500));
  EXPECT_EQ(at("shaft_proximal"), Eigen::Vector3d(-0.0046, -0.1000, 0.0300));
  EXPECT_EQ(at("shaft_distal"), Eigen::Vector3d(0.0178, -0.3000, 0.0137));
  const Joint& hip = m.joints[m.find_joint("hip")];
  EXPECT_EQ(at("hip_centre"),
            Eigen::Vector3d(hip.dofs[kTx].terms.at(0).constant, hip.dofs[kTy].terms.at(0).constant,
                            hip.dofs[kTz].terms.at(0).constant));
  EXPECT_EQ(at("femoral_head_centre"), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace reconsim
