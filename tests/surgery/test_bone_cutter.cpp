// The osteotomy's bone cutter is given, not installed: a session (or a direct
// apply_operation) cuts bones with the cutter it was handed, undo and redo use the
// same one, and without one the bones stay whole. A stand-in cutter records what
// it was asked and returns two one-triangle fragments.
#include <gtest/gtest.h>

#include <memory>

#include "surgery/SurgeryFixture.h"

namespace reconsim {
namespace {

using test::shipped_model;

Osteotomy femoral_cut() {
  Osteotomy o;
  o.segment = "femur";
  o.point = {0.0, -0.3, 0.0};
  o.normal = {0.0, 1.0, 0.0};
  o.new_segment = "distal_femur";
  return o;
}

BoneMesh triangle(double y) {
  BoneMesh mesh;
  mesh.vertices = {{0.0, y, 0.0}, {0.01, y, 0.0}, {0.0, y, 0.01}};
  mesh.polygons = {{0, 1, 2}};
  return mesh;
}

struct CutterCalls {
  int count = 0;
  int segment = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// Cuts every bone of the segment into a triangle below the plane and one above.
SegmentBoneCutter stand_in_cutter(std::shared_ptr<CutterCalls> calls) {
  return [calls](const Model& model, int segment, const Eigen::Vector3d& point,
                 const Eigen::Vector3d&) -> std::optional<SegmentBoneCut> {
    ++calls->count;
    calls->segment = segment;
    calls->point = point;
    SegmentBoneCut cut;
    for (std::size_t i = 0; i < model.segments[segment].bone_files.size(); ++i) {
      cut.below.push_back(triangle(-0.35));
      cut.above.push_back(triangle(-0.25));
    }
    return cut;
  };
}

TEST(BoneCutter, ASessionCutsBonesWithTheCutterItWasGiven) {
  auto calls = std::make_shared<CutterCalls>();
  SurgerySession session(shipped_model(), stand_in_cutter(calls));
  session.apply(femoral_cut());
  EXPECT_EQ(calls->count, 1);
  EXPECT_EQ(calls->segment, shipped_model().find_segment("femur"));
  EXPECT_EQ(calls->point, Eigen::Vector3d(0.0, -0.3, 0.0));
  const Model& cut = session.model();
  const auto& fragment_bones = cut.segments[cut.find_segment("distal_femur")].bone_files;
  ASSERT_EQ(fragment_bones.size(), 1u);
  ASSERT_EQ(cut.made_bones.count(fragment_bones[0]), 1u);
  // The distal side (the knee's) is below the plane: the fragment has the lower triangle.
  EXPECT_EQ(*cut.made_bones.at(fragment_bones[0]), triangle(-0.35));

  session.undo();
  EXPECT_TRUE(session.model().made_bones.empty());
  session.redo();
  EXPECT_EQ(calls->count, 2);
  EXPECT_EQ(session.model().made_bones.size(), 2u);
}

TEST(BoneCutter, WithoutACutterOrWithBonesFalseTheBonesStayWhole) {
  SurgerySession without(shipped_model());
  without.apply(femoral_cut());
  EXPECT_TRUE(without.model().made_bones.empty());
  const Model& m = without.model();
  EXPECT_EQ(m.segments[m.find_segment("femur")].bone_files,
            shipped_model().segments[shipped_model().find_segment("femur")].bone_files);

  auto calls = std::make_shared<CutterCalls>();
  SurgerySession session(shipped_model(), stand_in_cutter(calls));
  Osteotomy o = femoral_cut();
  o.cut_bones = false;
  session.apply(o);
  EXPECT_EQ(calls->count, 0);
  EXPECT_TRUE(session.model().made_bones.empty());
}

TEST(BoneCutter, ApplyOperationTakesTheCutterToo) {
  auto calls = std::make_shared<CutterCalls>();
  Model model = shipped_model();
  apply_operation(model, shipped_model(), femoral_cut(), stand_in_cutter(calls));
  EXPECT_EQ(calls->count, 1);
  EXPECT_EQ(model.made_bones.size(), 2u);
  Model whole = shipped_model();
  apply_operation(whole, shipped_model(), femoral_cut());
  EXPECT_TRUE(whole.made_bones.empty());
}

}  // namespace
}  // namespace reconsim
