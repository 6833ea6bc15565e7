// The operations on wraps: a muscle's wrap added and removed, a wrap object's
// sizes, placement, quadrant and active flag changed; each undone exactly, replayed
// from the recorded operations, written as its Lua line, and refused with a message
// (the model unchanged) on bad input. Also what the other operations do to wraps:
// path points added and deleted keep each wrap's range on the same points, and the
// osteotomy carries the wrap objects of the moving fragment.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "reconsim/model/Kinematics.h"
#include "reconsim/model/Units.h"
#include "reconsim/surgery/Osteotomy.h"
#include "surgery/SurgeryFixture.h"

namespace reconsim {
namespace {

using test::model_differences;
using test::shipped_model_with_wraps;

class WrapOperations : public ::testing::Test {
 protected:
  SurgerySession session{shipped_model_with_wraps()};
  const Model& model() const { return session.model(); }
  const Muscle& muscle(const char* name) const {
    const int m = model().find_muscle(name);
    EXPECT_GE(m, 0) << name;
    return model().muscles.at(m);
  }
  const WrapObject& object(const char* name) const {
    const int w = model().find_wrap_object(name);
    EXPECT_GE(w, 0) << name;
    return model().wrap_objects.at(w);
  }
  std::string last_line() const {
    const std::string text = session.procedure();
    const std::size_t end = text.find_last_of('\n');
    const std::size_t begin = text.find_last_of('\n', end - 1);
    return text.substr(begin + 1, end - begin - 1);
  }
  // `op` is refused with a message containing `words`, and the model stays as it was.
  void expect_refused(const Operation& op, const std::string& words) {
    const Model before = model();
    try {
      session.apply(op);
      ADD_FAILURE() << "accepted " << to_lua(model(), op);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos)
          << "message: " << e.what() << "\nexpected: " << words;
    }
    EXPECT_TRUE(model_differences(model(), before).empty());
  }
  // Undo gives back exactly `before`, redo exactly the model after the edit.
  void expect_undo_redo_exact(const Model& before) {
    const Model after = model();
    session.undo();
    EXPECT_EQ(model_differences(model(), before), std::vector<std::string>{});
    session.redo();
    EXPECT_EQ(model_differences(model(), after), std::vector<std::string>{});
  }
};

TEST_F(WrapOperations, AddingAWrapPutsItAtItsPositionInTheMusclesList) {
  const Model before = model();
  const int knee = model().find_wrap_object("KneeCylinder");
  const int plateau = model().find_wrap_object("TibialPlateau");
  // RF has no wraps; VASLAT has KneeCylinder then Trochanter.
  session.apply(AddMuscleWrap{"VASLAT", "TibialPlateau", WrapMethod::Axial, 3, 5, 1});
  ASSERT_EQ(muscle("VASLAT").wraps.size(), 3u);
  EXPECT_EQ(muscle("VASLAT").wraps[0].object, knee);
  EXPECT_EQ(muscle("VASLAT").wraps[1], (MuscleWrap{plateau, WrapMethod::Axial, 3, 5}));
  EXPECT_EQ(muscle("VASLAT").wraps[2].object, model().find_wrap_object("Trochanter"));
  EXPECT_EQ(last_line(),
            "m:add_wrap(\"VASLAT\", {object = \"TibialPlateau\", method = \"axial\", "
            "range = {3, 5}, position = 2})");
  EXPECT_EQ(part_changed_by(model(), Operation{RemoveMuscleWrap{"VASLAT", "TibialPlateau"}}).kind,
            ModelPart::Kind::Muscle);
  expect_undo_redo_exact(before);

  // Bounds below 1 are stored as -1, "the first / the last point".
  session.apply(AddMuscleWrap{"RF", "KneeCylinder", WrapMethod::Hybrid, 0, -7, 0});
  EXPECT_EQ(muscle("RF").wraps.at(0), (MuscleWrap{knee, WrapMethod::Hybrid, -1, -1}));
  EXPECT_EQ(last_line(),
            "m:add_wrap(\"RF\", {object = \"KneeCylinder\", method = \"hybrid\", "
            "range = {-1, -1}, position = 1})");
}

TEST_F(WrapOperations, RemovingAWrapTakesOnlyThatOne) {
  const Model before = model();
  session.apply(RemoveMuscleWrap{"VASLAT", "KneeCylinder"});
  ASSERT_EQ(muscle("VASLAT").wraps.size(), 1u);
  EXPECT_EQ(muscle("VASLAT").wraps[0], before.muscles[before.find_muscle("VASLAT")].wraps[1]);
  EXPECT_EQ(muscle("MEDGAS").wraps.size(), 1u);  // the object stays for the others
  EXPECT_EQ(last_line(), "m:remove_wrap(\"VASLAT\", \"KneeCylinder\")");
  expect_undo_redo_exact(before);
}

TEST_F(WrapOperations, BadWrapsOfAMuscleAreRefusedWithTheReason) {
  expect_refused(AddMuscleWrap{"VASLATT", "KneeCylinder"}, "unknown muscle 'VASLATT'");
  expect_refused(AddMuscleWrap{"RF", "KneeCylindr"},
                 "unknown wrap object 'KneeCylindr' (did you mean 'KneeCylinder'?)");
  expect_refused(AddMuscleWrap{"RF", "kneecylinder"}, "case-sensitive");
  const int rf_points = static_cast<int>(muscle("RF").points.size());
  expect_refused(AddMuscleWrap{"RF", "KneeCylinder", WrapMethod::Hybrid, 1, rf_points + 1},
                 "is not within its points 1.." + std::to_string(rf_points));
  expect_refused(AddMuscleWrap{"RF", "KneeCylinder", WrapMethod::Hybrid, 2, 2}, "first before");
  expect_refused(AddMuscleWrap{"RF", "KneeCylinder", WrapMethod::Hybrid, rf_points, -1},
                 "first before");
  expect_refused(AddMuscleWrap{"RF", "KneeCylinder", WrapMethod::Hybrid, -1, -1, 1},
                 "cannot be put at position 2 (it has 0 wraps)");
  expect_refused(AddMuscleWrap{"RF", "KneeCylinder", WrapMethod::Hybrid, -1, -1, -1},
                 "cannot be put at position 0");
  expect_refused(AddMuscleWrap{"MEDGAS", "KneeCylinder"}, "already wraps over KneeCylinder");
  expect_refused(RemoveMuscleWrap{"RF", "KneeCylinder"}, "does not wrap over KneeCylinder");
  expect_refused(RemoveMuscleWrap{"RF", "Nothing"}, "unknown wrap object 'Nothing'");

  SurgerySession plain(test::shipped_model());
  try {
    plain.apply(AddMuscleWrap{"RF", "KneeCylinder"});
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the model has no wrap objects"), std::string::npos)
        << e.what();
  }
}

TEST_F(WrapOperations, SizesChangeOnlyThoseGivenAndOnlyThoseTheShapeHas) {
  const Model before = model();
  SetWrapSize cylinder;
  cylinder.object = "KneeCylinder";
  cylinder.length = 0.12;
  session.apply(cylinder);
  EXPECT_EQ(object("KneeCylinder").length, 0.12);
  EXPECT_EQ(object("KneeCylinder").radius, 0.025);
  EXPECT_EQ(last_line(), "m:set_wrap_size(\"KneeCylinder\", {length = 0.12})");
  for (const char* other : {"Trochanter", "TibialPlateau", "PelvicRing"}) {
    EXPECT_EQ(object(other), before.wrap_objects[before.find_wrap_object(other)]) << other;
  }
  EXPECT_EQ(part_changed_by(model(), Operation{cylinder}).kind, ModelPart::Kind::WrapObject);
  EXPECT_EQ(part_changed_by(model(), Operation{cylinder}).index,
            model().find_wrap_object("KneeCylinder"));
  expect_undo_redo_exact(before);

  SetWrapSize ellipsoid;
  ellipsoid.object = "TibialPlateau";
  ellipsoid.dimensions = Eigen::Vector3d(0.05, 0.035, 0.025);
  session.apply(ellipsoid);
  EXPECT_EQ(object("TibialPlateau").dimensions, Eigen::Vector3d(0.05, 0.035, 0.025));
  EXPECT_EQ(last_line(), "m:set_wrap_size(\"TibialPlateau\", {dimensions = {0.05, 0.035, 0.025}})");

  SetWrapSize torus;
  torus.object = "PelvicRing";
  torus.inner_radius = 0.02;
  torus.outer_radius = 0.06;
  session.apply(torus);
  EXPECT_EQ(object("PelvicRing").inner_radius, 0.02);
  EXPECT_EQ(object("PelvicRing").outer_radius, 0.06);

  SetWrapSize sphere;
  sphere.object = "Trochanter";
  sphere.radius = 0.035;
  session.apply(sphere);
  EXPECT_EQ(object("Trochanter").radius, 0.035);
}

TEST_F(WrapOperations, BadSizesAreRefusedWithTheReason) {
  auto size = [](const char* o) {
    SetWrapSize s;
    s.object = o;
    return s;
  };
  SetWrapSize zero = size("KneeCylinder");
  zero.radius = 0.0;
  expect_refused(zero, "wrap object KneeCylinder: a cylinder's radius must be > 0");
  SetWrapSize negative = size("KneeCylinder");
  negative.length = -0.1;
  expect_refused(negative, "a cylinder's length must be > 0");
  SetWrapSize nan = size("Trochanter");
  nan.radius = std::nan("");
  expect_refused(nan, "a sphere's radius must be > 0");
  SetWrapSize flat = size("TibialPlateau");
  flat.dimensions = Eigen::Vector3d(0.04, 0.0, 0.02);
  expect_refused(flat, "each of an ellipsoid's three dimensions must be > 0");
  SetWrapSize fat = size("PelvicRing");
  fat.inner_radius = 0.05;  // its ring is 0.05
  expect_refused(fat, "inner (tube) radius must be smaller");
  SetWrapSize wrong = size("Trochanter");
  wrong.length = 0.1;
  expect_refused(wrong, "Trochanter is a sphere: it has no length (its sizes: radius)");
  SetWrapSize dims = size("KneeCylinder");
  dims.dimensions = Eigen::Vector3d(0.1, 0.1, 0.1);
  expect_refused(dims, "it has no dimensions (its sizes: radius and length)");
  expect_refused(size("KneeCylinder"), "names no size");
  SetWrapSize unknown = size("Knee");
  unknown.radius = 0.1;
  expect_refused(unknown, "unknown wrap object 'Knee'");
}

TEST_F(WrapOperations, PlacementQuadrantAndActiveChangeTheObjectAndUndo) {
  const Model before = model();
  SetWrapPlacement place;
  place.object = "KneeCylinder";
  place.translation = Eigen::Vector3d(0.01, -0.41, 0.0);
  place.rotation = Eigen::Vector3d(degrees_to_radians(10), 0.0, degrees_to_radians(-5));
  session.apply(place);
  EXPECT_EQ(object("KneeCylinder").translation, *place.translation);
  EXPECT_EQ(object("KneeCylinder").xyz_body_rotation, *place.rotation);
  EXPECT_EQ(object("KneeCylinder").segment, before.find_segment("femur"));
  EXPECT_EQ(last_line(),
            "m:set_wrap_placement(\"KneeCylinder\", {translation = {0.01, -0.41, 0}, "
            "rotation = {10, 0, -5}})");
  expect_undo_redo_exact(before);

  SetWrapPlacement move;
  move.object = "KneeCylinder";
  move.segment = "tibia";
  session.apply(move);
  EXPECT_EQ(object("KneeCylinder").segment, model().find_segment("tibia"));
  EXPECT_EQ(object("KneeCylinder").translation, *place.translation);  // the numbers stay
  EXPECT_EQ(last_line(), "m:set_wrap_placement(\"KneeCylinder\", {segment = \"tibia\"})");

  session.apply(SetWrapQuadrant{"KneeCylinder", "-Y"});
  EXPECT_EQ(object("KneeCylinder").quadrant, (WrapQuadrant{1, -1}));
  EXPECT_EQ(last_line(), "m:set_wrap_quadrant(\"KneeCylinder\", \"-Y\")");
  session.apply(SetWrapQuadrant{"KneeCylinder", "none"});
  EXPECT_FALSE(object("KneeCylinder").quadrant.constrained());

  session.apply(SetWrapActive{"Trochanter", false});
  EXPECT_FALSE(object("Trochanter").active);
  EXPECT_EQ(last_line(), "m:set_wrap_active(\"Trochanter\", false)");

  for (int i = 0; i < 5; ++i) session.undo();
  EXPECT_EQ(model_differences(model(), before), std::vector<std::string>{});
}

TEST_F(WrapOperations, BadPlacementsAndQuadrantsAreRefused) {
  expect_refused(SetWrapQuadrant{"KneeCylinder", "+w"}, "unknown quadrant '+w'");
  expect_refused(SetWrapQuadrant{"KneeCylinder", ""}, "unknown quadrant ''");
  expect_refused(SetWrapQuadrant{"Kne", "x"}, "unknown wrap object 'Kne'");
  expect_refused(SetWrapActive{"Kne", true}, "unknown wrap object 'Kne'");
  SetWrapPlacement nowhere;
  nowhere.object = "KneeCylinder";
  nowhere.segment = "femr";
  expect_refused(nowhere, "unknown segment 'femr'");
  SetWrapPlacement infinite;
  infinite.object = "KneeCylinder";
  infinite.translation = Eigen::Vector3d(0.0, INFINITY, 0.0);
  expect_refused(infinite, "is not a finite point");
  SetWrapPlacement turned;
  turned.object = "KneeCylinder";
  turned.rotation = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
  expect_refused(turned, "is not a finite point");
  SetWrapPlacement nothing;
  nothing.object = "KneeCylinder";
  expect_refused(nothing, "names no segment, translation or rotation");
}

TEST_F(WrapOperations, TheRecordedOperationsReplayExactly) {
  session.apply(AddMuscleWrap{"RF", "KneeCylinder", WrapMethod::Hybrid, 2, -1, 0});
  SetWrapSize size;
  size.object = "KneeCylinder";
  size.radius = 0.03;
  session.apply(size);
  SetWrapPlacement place;
  place.object = "PelvicRing";
  place.rotation = Eigen::Vector3d(0.3, 0.2, 0.1);
  session.apply(place);
  session.apply(SetWrapQuadrant{"Trochanter", "z"});
  session.apply(SetWrapActive{"TibialPlateau", false});
  session.apply(RemoveMuscleWrap{"VASLAT", "Trochanter"});
  SurgerySession replay(shipped_model_with_wraps());
  for (const Operation& op : session.operations()) replay.apply(op);
  EXPECT_EQ(model_differences(replay.model(), model()), std::vector<std::string>{});
  EXPECT_EQ(replay.procedure(), session.procedure());
}

// ---- what the other operations do to wraps ----------------------------------------

// The path points a wrap's range ends on (1-based bounds; -1 gives the end).
std::pair<PathPoint, PathPoint> range_points(const Muscle& muscle, const MuscleWrap& wrap) {
  const int first = wrap.first < 1 ? 1 : wrap.first;
  const int last = wrap.last < 1 ? static_cast<int>(muscle.points.size()) : wrap.last;
  return {muscle.points.at(first - 1), muscle.points.at(last - 1)};
}

TEST_F(WrapOperations, AddedPointsKeepEachRangeOnTheSamePoints) {
  // VASLAT: KneeCylinder on 2..5, Trochanter on 1..2. A point before every position.
  const int n = static_cast<int>(muscle("VASLAT").points.size());
  for (int index = 0; index <= n; ++index) {
    SurgerySession s(shipped_model_with_wraps());
    const Muscle before = s.model().muscles[s.model().find_muscle("VASLAT")];
    s.apply(AddPathPoint{"VASLAT", index, "femur", {0.03, -0.3, 0.03}});
    const Muscle& after = s.model().muscles[s.model().find_muscle("VASLAT")];
    ASSERT_EQ(after.wraps.size(), before.wraps.size());
    for (std::size_t w = 0; w < after.wraps.size(); ++w) {
      EXPECT_EQ(range_points(after, after.wraps[w]), range_points(before, before.wraps[w]))
          << "point added at " << index + 1 << ", wrap " << w;
      // The new point is inside the range exactly when it went between its ends.
      const bool inside = index + 1 > before.wraps[w].first && index + 1 <= before.wraps[w].last;
      EXPECT_EQ(after.wraps[w].last - after.wraps[w].first,
                before.wraps[w].last - before.wraps[w].first + (inside ? 1 : 0));
    }
    // MEDGAS's whole-path range stays -1..-1.
    EXPECT_EQ(s.model().muscles[s.model().find_muscle("MEDGAS")].wraps[0].first, -1);
    s.undo();
    EXPECT_EQ(model_differences(s.model(), shipped_model_with_wraps()), std::vector<std::string>{});
  }
}

TEST_F(WrapOperations, DeletedPointsKeepEachRangeOnTheSamePointsOrItsNeighbour) {
  // VASLAT has 5 points; KneeCylinder 2..5 and Trochanter 1..2. Deleting point 3 or 4
  // (inside KneeCylinder's range) shortens that range by one, on the same end points.
  for (int deleted : {3, 4}) {
    SurgerySession s(shipped_model_with_wraps());
    const Muscle before = s.model().muscles[s.model().find_muscle("VASLAT")];
    s.apply(DeletePathPoint{"VASLAT", deleted - 1});
    const Muscle& after = s.model().muscles[s.model().find_muscle("VASLAT")];
    EXPECT_EQ(after.wraps[0], (MuscleWrap{before.wraps[0].object, WrapMethod::Hybrid, 2, 4}));
    EXPECT_EQ(range_points(after, after.wraps[0]), range_points(before, before.wraps[0]));
    EXPECT_EQ(after.wraps[1], before.wraps[1]);
  }
  // Deleting point 5, KneeCylinder's last: the range ends on the point before (4).
  SurgerySession s(shipped_model_with_wraps());
  const Muscle before = s.model().muscles[s.model().find_muscle("VASLAT")];
  // Point 4 has a range, so point 5 cannot go (the path would end on it); move the
  // range off first: clear it.
  s.apply(ClearPointRange{"VASLAT", 3, ""});
  s.apply(DeletePathPoint{"VASLAT", 4});
  const Muscle& after = s.model().muscles[s.model().find_muscle("VASLAT")];
  EXPECT_EQ(after.wraps[0].first, 2);
  EXPECT_EQ(after.wraps[0].last, 4);
  EXPECT_EQ(after.points[3].position, before.points[3].position);

  // Point 2 ends Trochanter's range 1..2 and starts KneeCylinder's 2..5: deleting it
  // would leave 1..1, no segment of the path, and is refused with the wrap named.
  expect_refused(DeletePathPoint{"VASLAT", 1},
                 "would leave the range {1, 2} of its wrap over Trochanter without a segment");
}

TEST_F(WrapOperations, RestoredAndRemovedMusclesKeepTheWrapsConsistent) {
  session.apply(AddMuscleWrap{"VASLAT", "TibialPlateau", WrapMethod::Hybrid, -1, -1, 2});
  session.apply(RestoreMuscle{"VASLAT"});
  EXPECT_EQ(muscle("VASLAT").wraps,
            shipped_model_with_wraps().muscles[model().find_muscle("VASLAT")].wraps);
  // Removing a muscle leaves the objects and the other muscles' wraps on them.
  const int knee = model().find_wrap_object("KneeCylinder");
  session.apply(RemoveMuscle{"VASLAT"});
  EXPECT_EQ(model().wrap_objects.size(), shipped_model_with_wraps().wrap_objects.size());
  EXPECT_EQ(muscle("MEDGAS").wraps.at(0).object, knee);
  EXPECT_EQ(model().wrap_objects[knee].name, "KneeCylinder");
}

// A femoral osteotomy below the trochanter: the knee's cylinder goes with the distal
// fragment and turns with it; the trochanter's sphere stays on the femur.
TEST_F(WrapOperations, TheOsteotomyCarriesTheWrapObjectsOfTheMovingFragment) {
  Osteotomy cut;
  cut.segment = "femur";
  cut.point = {0.0, -0.3, 0.0};
  cut.normal = {0.0, 1.0, 0.0};
  cut.axis = {0.2, 1.0, 0.1};
  cut.angle = degrees_to_radians(25);
  cut.pivot = {0.0, -0.3, 0.0};
  cut.translation = {0.004, -0.01, 0.002};
  cut.cut_bones = false;
  const Model before = model();
  const WrapObject knee_before = object("KneeCylinder");
  State pose_before(before);
  update_kinematics(before, pose_before);

  session.apply(cut);
  const int femur = model().find_segment("femur");
  const int fragment = model().find_segment("femur_distal");
  ASSERT_GE(fragment, 0);
  EXPECT_EQ(object("KneeCylinder").segment, fragment);
  EXPECT_EQ(object("KneeCylinder").translation, knee_before.translation);
  EXPECT_EQ(object("KneeCylinder").xyz_body_rotation, knee_before.xyz_body_rotation);
  EXPECT_EQ(object("Trochanter").segment, femur);
  EXPECT_EQ(object("TibialPlateau").segment, model().find_segment("tibia"));

  // Where the cylinder is now, in the root frame: its centre and its axis (the frame's
  // z) moved by x_femur = R (x - pivot) + pivot + translation, against the femur.
  State pose(model());
  update_kinematics(model(), pose);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(cut.angle, cut.axis.normalized()).toRotationMatrix();
  const RigidTransform& femur_to_root = pose.segment_to_root[femur];
  const Eigen::Vector3d c = knee_before.translation;
  const Eigen::Vector3d expected_centre =
      femur_to_root.apply(R * (c - cut.pivot) + cut.pivot + cut.translation);
  const Eigen::Vector3d centre = pose.segment_to_root[fragment].apply(object("KneeCylinder").translation);
  EXPECT_LT((centre - expected_centre).norm(), 1e-12);
  const Eigen::Vector3d rot = knee_before.xyz_body_rotation;
  const Eigen::Matrix3d wrap_frame = (Eigen::AngleAxisd(rot.x(), Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(rot.y(), Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(rot.z(), Eigen::Vector3d::UnitZ()))
                                         .toRotationMatrix();
  const Eigen::Vector3d axis = pose.segment_to_root[fragment].rotation * wrap_frame.col(2);
  const Eigen::Vector3d expected_axis = femur_to_root.rotation * R * wrap_frame.col(2);
  EXPECT_LT((axis - expected_axis).norm(), 1e-12);
  // It did move: the rotation is not about the cylinder's axis.
  EXPECT_GT((centre - pose_before.segment_to_root[femur].apply(c)).norm(), 0.005);
  // The trochanter's sphere did not.
  const Eigen::Vector3d t = object("Trochanter").translation;
  EXPECT_LT((pose.segment_to_root[femur].apply(t) - pose_before.segment_to_root[femur].apply(t)).norm(),
            1e-12);

  session.undo();
  EXPECT_EQ(model_differences(model(), before), std::vector<std::string>{});

  // A proximal move takes the sphere and leaves the cylinder.
  cut.moving = Osteotomy::Moving::Proximal;
  session.apply(cut);
  const int proximal = model().find_segment("femur_proximal");
  EXPECT_EQ(object("Trochanter").segment, proximal);
  EXPECT_EQ(object("KneeCylinder").segment, femur);
}

// Random sequences of wrap and path point edits: every range stays within its
// muscle's points with the first before the last, and undoing all of them gives back
// exactly the model they started from.
TEST(WrapOperationProperties, RandomEditsKeepEveryRangeValidAndUndoExactly) {
  const Model& original = shipped_model_with_wraps();
  std::mt19937 rng(20261218);
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const char* muscles[] = {"VASLAT", "MEDGAS", "SAR", "RF", "FLEXDIG"};
  int applied = 0, refused = 0;
  for (int sequence = 0; sequence < 200; ++sequence) {
    SurgerySession session(original);
    for (int step = 0; step < 10; ++step) {
      const Model& model = session.model();
      const std::string name = muscles[integer(0, 4)];
      const Muscle& m = model.muscles[model.find_muscle(name)];
      const int n = static_cast<int>(m.points.size());
      const std::string object = model.wrap_objects[integer(0, 3)].name;
      Operation op;
      switch (integer(0, 3)) {
        case 0:
          op = AddMuscleWrap{name, object, WrapMethod::Hybrid, integer(-1, n), integer(-1, n + 1),
                             integer(0, static_cast<int>(m.wraps.size()))};
          break;
        case 1: op = RemoveMuscleWrap{name, object}; break;
        case 2:
          op = AddPathPoint{name, integer(0, n), "femur", {0.01 * integer(-3, 3), -0.3, 0.0}};
          break;
        default: op = DeletePathPoint{name, integer(0, n - 1)}; break;
      }
      try {
        session.apply(op);
        ++applied;
      } catch (const std::invalid_argument&) {
        ++refused;
      }
      for (const Muscle& muscle : session.model().muscles) {
        const int count = static_cast<int>(muscle.points.size());
        for (const MuscleWrap& w : muscle.wraps) {
          const int first = w.first < 1 ? 1 : w.first;
          const int last = w.last < 1 ? count : w.last;
          ASSERT_TRUE(1 <= first && first < last && last <= count)
              << muscle.name << " range " << w.first << ".." << w.last << " of " << count
              << " points after " << to_lua(session.model(), op);
        }
      }
    }
    while (session.can_undo()) session.undo();
    ASSERT_EQ(model_differences(session.model(), original), std::vector<std::string>{});
  }
  EXPECT_GT(applied, 500);
  EXPECT_GT(refused, 100);
}

}  // namespace
}  // namespace reconsim
