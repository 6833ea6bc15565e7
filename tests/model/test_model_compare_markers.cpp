// compare_models on what an osteotomy adds to a model: the segments' markers and the
// bones made in the session (Model::made_bones). Each difference is found and named,
// the tolerances apply, and each comparison can be switched off.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "reconsim/model/ModelCompare.h"

namespace reconsim {
namespace {

BoneMesh triangle(double z = 0.0) {
  BoneMesh mesh;
  mesh.vertices = {{0.0, 0.0, z}, {0.01, 0.0, z}, {0.0, 0.01, z}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.polygons = {{0, 1, 2}};
  return mesh;
}

Model two_segments() {
  Model m;
  m.name = "markers";
  Segment pelvis;
  pelvis.name = "pelvis";
  pelvis.markers = {{"r_sacroiliac", {-0.128, 0.0385, 0.05}},
                    {"acetabular_roof", {-0.0707, -0.04, 0.101}, 2.0, true, false}};
  Segment femur;
  femur.name = "femur";
  femur.bone_files = {"bones/r_femur_cut.asc"};
  femur.markers = {{"shaft_proximal", {-0.0046, -0.1, 0.03}}};
  m.segments = {pelvis, femur};
  m.made_bones["bones/r_femur_cut.asc"] = std::make_shared<const BoneMesh>(triangle());
  return m;
}

bool mentions(const std::vector<std::string>& differences, const std::string& text) {
  for (const std::string& d : differences) {
    if (d.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(CompareMarkers, AModelEqualsItsCopy) {
  const Model a = two_segments();
  Model b = a;
  // Made bones are compared by their meshes, not by the pointers.
  b.made_bones["bones/r_femur_cut.asc"] = std::make_shared<const BoneMesh>(triangle());
  EXPECT_EQ(compare_models(a, b), std::vector<std::string>{});
}

TEST(CompareMarkers, FindsAMovedMarkerAndNamesIt) {
  const Model a = two_segments();
  Model b = a;
  b.segments[0].markers[1].position.y() += 1e-6;
  const std::vector<std::string> d = compare_models(a, b);
  ASSERT_EQ(d.size(), 1u) << d.front();
  EXPECT_TRUE(mentions(d, "segment pelvis marker acetabular_roof y")) << d.front();
  // Within a tolerance it is the same marker.
  CompareOptions loose;
  loose.absolute_tolerance = 1e-5;
  EXPECT_EQ(compare_models(a, b, loose), std::vector<std::string>{});
  CompareOptions no_markers;
  no_markers.compare_markers = false;
  EXPECT_EQ(compare_models(a, b, no_markers), std::vector<std::string>{});
}

TEST(CompareMarkers, FindsEachOtherDifferenceOfTheMarkers) {
  const Model a = two_segments();
  Model renamed = a, weighted = a, unfixed = a, hidden = a, removed = a;
  renamed.segments[1].markers[0].name = "shaft_top";
  weighted.segments[0].markers[0].weight = 0.5;
  unfixed.segments[0].markers[1].fixed = false;
  hidden.segments[1].markers[0].hidden = true;
  removed.segments[0].markers.pop_back();
  EXPECT_TRUE(mentions(compare_models(a, renamed), "marker shaft_proximal name"));
  EXPECT_TRUE(mentions(compare_models(a, weighted), "marker r_sacroiliac weight: 1 vs 0.5"));
  EXPECT_TRUE(mentions(compare_models(a, unfixed), "marker acetabular_roof fixed: yes vs no"));
  EXPECT_TRUE(mentions(compare_models(a, hidden), "marker shaft_proximal hidden: no vs yes"));
  EXPECT_TRUE(mentions(compare_models(a, removed), "number of segment pelvis markers: 2 vs 1"));
}

TEST(CompareMarkers, FindsADifferingMadeBone) {
  const Model a = two_segments();
  Model b = a;
  BoneMesh moved = triangle();
  moved.vertices[2].x() += 1e-9;
  b.made_bones["bones/r_femur_cut.asc"] = std::make_shared<const BoneMesh>(moved);
  EXPECT_EQ(compare_models(a, b),
            std::vector<std::string>{"made bone bones/r_femur_cut.asc differs"});
  CompareOptions loose;
  loose.absolute_tolerance = 1e-6;
  EXPECT_EQ(compare_models(a, b, loose), std::vector<std::string>{});
  CompareOptions no_bones;
  no_bones.compare_made_bones = false;
  EXPECT_EQ(compare_models(a, b, no_bones), std::vector<std::string>{});

  // Other polygons, other normals: differs whatever the tolerance.
  BoneMesh turned = triangle();
  turned.polygons = {{0, 2, 1}};
  b.made_bones["bones/r_femur_cut.asc"] = std::make_shared<const BoneMesh>(turned);
  EXPECT_EQ(compare_models(a, b, loose).size(), 1u);
  BoneMesh unshaded = triangle();
  unshaded.normals.clear();
  b.made_bones["bones/r_femur_cut.asc"] = std::make_shared<const BoneMesh>(unshaded);
  EXPECT_EQ(compare_models(a, b, loose),
            std::vector<std::string>{"made bone bones/r_femur_cut.asc differs"});
}

TEST(CompareMarkers, FindsAMadeBoneInOnlyOneModel) {
  const Model a = two_segments();
  Model b = a;
  b.made_bones.clear();
  b.made_bones["bones/r_pelvis_cut.asc"] = std::make_shared<const BoneMesh>(triangle(0.5));
  const std::vector<std::string> d = compare_models(a, b);
  EXPECT_EQ(d, (std::vector<std::string>{
                   "made bone bones/r_femur_cut.asc is only in the first model",
                   "made bone bones/r_pelvis_cut.asc is only in the second model"}));
}

}  // namespace
}  // namespace reconsim
