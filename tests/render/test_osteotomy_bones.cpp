// An osteotomy cuts the segment's bones: with the render layer's cutter given to
// the session (render/OsteotomyBones.h), a femoral cut on the shipped model
// splits r_femur into two closed made bones, one per fragment, that together hold
// the femur's volume; saving writes them beside the joint file and the saved model
// reads them back as ordinary bone files; undo removes them; `bones = false` and a
// program without a cutter leave the bones whole; a bone that cannot be cut stops
// the osteotomy with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "common/TestPaths.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/model/MeshFacts.h"
#include "reconsim/render/OsteotomyBones.h"
#include "reconsim/render/Scene.h"
#include "reconsim/surgery/SurgerySession.h"

namespace reconsim::render {
namespace {

namespace fs = std::filesystem;

// 0.3 m down the femoral shaft, the leg below moving (the dissertation's femur is
// about 0.4 m long): a derotation of 20 degrees about the shaft.
Osteotomy derotation() {
  Osteotomy o;
  o.segment = "femur";
  o.point = {0.0, -0.3, 0.0};
  o.normal = {0.0, 1.0, 0.0};
  o.axis = {0.0, 1.0, 0.0};
  o.angle = 20.0 * 3.14159265358979323846 / 180.0;
  o.pivot = o.point;
  o.new_segment = "distal_femur";
  return o;
}

class OsteotomyBones : public ::testing::Test {
 protected:
  void SetUp() override { model_ = load_model(test::shipped_joint_file()).model; }
  Model model_;
};

// A scaled bone (OpenSim's Mesh scale_factors, SIMM's segment `scale`) is cut as it
// is drawn: scaled. The fragments hold the scaled surface and carry no scale.
TEST_F(OsteotomyBones, AScaledBoneIsCutScaledAndItsFragmentsAreNotScaledAgain) {
  const BoneMesh femur = read_bone_file(model_.folder + "/bones/r_femur.asc");
  Segment& segment = model_.segments[model_.find_segment("femur")];
  ASSERT_EQ(segment.bone_files.size(), 1u);
  segment.bone_scales = {Eigen::Vector3d(1.0, 1.5, 1.0)};
  SurgerySession session(model_, cut_segment_bones);
  session.apply(derotation());
  const Model& cut = session.model();
  const Segment& fixed = cut.segments[cut.find_segment("femur")];
  const Segment& fragment = cut.segments[cut.find_segment("distal_femur")];
  ASSERT_EQ(fixed.bone_files.size(), 1u);
  ASSERT_EQ(fragment.bone_files.size(), 1u);
  EXPECT_EQ(fixed.bone_scale(0), Eigen::Vector3d::Ones());
  EXPECT_EQ(fragment.bone_scale(0), Eigen::Vector3d::Ones());
  double volume = 0.0;
  for (const auto& [name, mesh] : cut.made_bones) volume += enclosed_volume(*mesh);
  EXPECT_NEAR(volume, 1.5 * enclosed_volume(femur), 0.005 * 1.5 * enclosed_volume(femur));
  // The scaled femur reaches 1.5 times as far down its shaft.
  double lowest = 0.0, lowest_scaled = 0.0;
  for (const Eigen::Vector3d& v : femur.vertices) lowest = std::min(lowest, v.y());
  for (const Eigen::Vector3d& v : cut.made_bones.at(fragment.bone_files[0])->vertices) {
    lowest_scaled = std::min(lowest_scaled, v.y());
  }
  EXPECT_NEAR(lowest_scaled, 1.5 * lowest, 1e-12);
}

TEST_F(OsteotomyBones, FemoralCutSplitsTheFemurIntoTwoClosedFragments) {
  const BoneMesh femur = read_bone_file(model_.folder + "/bones/r_femur.asc");
  SurgerySession session(model_, cut_segment_bones);
  session.apply(derotation());
  const Model& cut = session.model();
  const int fixed = cut.find_segment("femur");
  const int fragment = cut.find_segment("distal_femur");
  ASSERT_EQ(cut.segments[fixed].bone_files,
            std::vector<std::string>{"bones/r_femur_distal_femur_fixed.asc"});
  ASSERT_EQ(cut.segments[fragment].bone_files,
            std::vector<std::string>{"bones/r_femur_distal_femur.asc"});
  ASSERT_EQ(cut.made_bones.size(), 2u);
  double volume = 0.0;
  for (const auto& [name, mesh] : cut.made_bones) {
    EXPECT_EQ(find_manifold_problem(*mesh), std::nullopt) << name;
    volume += enclosed_volume(*mesh);
  }
  EXPECT_NEAR(volume, enclosed_volume(femur), 0.005 * enclosed_volume(femur));
  // The fragment below the cut, the fixed part above it (the femur's frame).
  for (const Eigen::Vector3d& v : cut.made_bones.at("bones/r_femur_distal_femur.asc")->vertices) {
    EXPECT_LE(v.y(), -0.3 + 1e-12);
  }
  for (const Eigen::Vector3d& v :
       cut.made_bones.at("bones/r_femur_distal_femur_fixed.asc")->vertices) {
    EXPECT_GE(v.y(), -0.3 - 1e-12);
  }
  // The procedure replays to the same fragments.
  SurgerySession replay(model_, cut_segment_bones);
  for (const Operation& op : session.operations()) replay.apply(op);
  ASSERT_EQ(replay.model().made_bones.size(), 2u);
  for (const auto& [name, mesh] : cut.made_bones) {
    EXPECT_EQ(*replay.model().made_bones.at(name), *mesh) << name;
  }
}

TEST_F(OsteotomyBones, SavingWritesTheFragmentsAndTheSavedModelReadsThem) {
  SurgerySession session(model_, cut_segment_bones);
  session.apply(derotation());
  const fs::path folder = fs::path(testing::TempDir()) / "osteotomy_bones_save";
  fs::remove_all(folder);
  const SavedFiles saved = save_model(session.model(), folder.string(), "cut");
  ASSERT_EQ(saved.bone_files.size(), 2u);
  const Model back = load_model(saved.joint_file).model;
  EXPECT_EQ(back.segments[back.find_segment("distal_femur")].bone_files,
            session.model().segments[session.model().find_segment("distal_femur")].bone_files);
  for (const auto& [name, mesh] : session.model().made_bones) {
    ASSERT_TRUE(fs::exists(folder / name)) << name;
    EXPECT_EQ(read_bone_file((folder / name).string()), *mesh) << name;
  }
  // A second save without overwrite refuses rather than replace the fragments.
  EXPECT_THROW(save_model(session.model(), folder.string(), "other"), std::runtime_error);
  // A second cut of the saved (reloaded) model reads the fragment from its file.
  Osteotomy again = derotation();
  again.segment = "distal_femur";
  again.point = {0.0, -0.35, 0.0};
  again.new_segment = "lower";
  SurgerySession second(back, cut_segment_bones);
  second.apply(again);
  EXPECT_EQ(second.model().made_bones.size(), 2u);
  fs::remove_all(folder);
}

TEST_F(OsteotomyBones, UndoRemovesTheFragmentsAndTheSceneShowsEach) {
  SurgerySession session(model_, cut_segment_bones);
  session.apply(derotation());
  const ModelScene before(model_, model_.folder, RenderOptions{});
  const ModelScene after(session.model(), model_.folder, RenderOptions{});
  EXPECT_EQ(after.loaded_bone_count(), before.loaded_bone_count() + 1);
  session.undo();
  EXPECT_TRUE(session.model().made_bones.empty());
  EXPECT_EQ(session.model().segments, model_.segments);
}

TEST_F(OsteotomyBones, BonesFalseOrNoCutterLeavesTheBonesWhole) {
  Osteotomy o = derotation();
  o.cut_bones = false;
  SurgerySession session(model_, cut_segment_bones);
  session.apply(o);
  EXPECT_TRUE(session.model().made_bones.empty());
  EXPECT_EQ(session.model().segments[session.model().find_segment("femur")].bone_files,
            model_.segments[model_.find_segment("femur")].bone_files);
  EXPECT_NE(session.procedure().find("bones = false"), std::string::npos);
  SurgerySession without(model_);  // no cutter given
  without.apply(derotation());
  EXPECT_TRUE(without.model().made_bones.empty());
}

TEST_F(OsteotomyBones, AnOpenBoneIsRefusedWithTheWayOutAndTheModelKept) {
  // The femur as a made bone with one polygon missing: not a closed surface.
  BoneMesh open = read_bone_file(model_.folder + "/bones/r_femur.asc");
  open.polygons.pop_back();
  model_.made_bones["bones/r_femur"] = std::make_shared<const BoneMesh>(open);
  SurgerySession session(model_, cut_segment_bones);
  try {
    session.apply(derotation());
    FAIL() << "an open femur was cut";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("segment femur"), std::string::npos) << message;
    EXPECT_NE(message.find("bones = false"), std::string::npos) << message;
  }
  EXPECT_FALSE(session.can_undo());
  EXPECT_EQ(session.model().segments, model_.segments);
  EXPECT_EQ(session.model().made_bones.size(), 1u);
}

}  // namespace
}  // namespace reconsim::render
