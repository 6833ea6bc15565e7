// The muscle editor's logic for wraps, without a window, on the shipped model with
// one wrap surface of each shape (tests/surgery/SurgeryFixture.h): the rows of the
// wrap table, the objects "Add wrap" offers, and the operations adding and removing
// a wrap become (checked by applying them), or the reason one is refused.
#include <gtest/gtest.h>

#include "muscle_editor/MuscleEditorLogic.h"
#include "surgery/SurgeryFixture.h"

using namespace reconsim;
using namespace reconsim::muscle_editor;

namespace {

const Model& wrapped() { return test::shipped_model_with_wraps(); }

MuscleEditorLogic muscle(const Model& model, const char* name) {
  const int m = model.find_muscle(name);
  EXPECT_GE(m, 0) << name;
  return MuscleEditorLogic(model, m);
}

Model applied(const Operation& op) {
  Model model = wrapped();
  apply_operation(model, wrapped(), op);
  return model;
}

using Row = std::array<QString, 4>;

TEST(MuscleEditorWraps, TheTableListsEachWrapsObjectShapeMethodAndRange) {
  const MuscleEditorLogic vaslat = muscle(wrapped(), "VASLAT");
  ASSERT_EQ(vaslat.wrapCount(), 2);
  EXPECT_EQ(vaslat.wrapRow(0), (Row{"KneeCylinder", "cylinder", "hybrid", "2..5"}));
  EXPECT_EQ(vaslat.wrapRow(1), (Row{"Trochanter", "sphere", "hybrid", "1..2"}));
  EXPECT_EQ(muscle(wrapped(), "SAR").wrapRow(0),
            (Row{"TibialPlateau", "ellipsoid", "midpoint", "all"}));
  EXPECT_EQ(muscle(wrapped(), "RF").wrapCount(), 0);

  // Open ends read as the path's start and end.
  const Model model = applied(AddMuscleWrap{"RF", "PelvicRing", WrapMethod::Axial, 2, -1, 0});
  EXPECT_EQ(muscle(model, "RF").wrapRow(0), (Row{"PelvicRing", "torus", "axial", "2..end"}));
  const Model other = applied(AddMuscleWrap{"RF", "PelvicRing", WrapMethod::Hybrid, -1, 3, 0});
  EXPECT_EQ(muscle(other, "RF").wrapRow(0), (Row{"PelvicRing", "torus", "hybrid", "start..3"}));
}

TEST(MuscleEditorWraps, AddOffersTheObjectsNotYetWrappedOver) {
  const Model& model = wrapped();
  EXPECT_EQ(muscle(model, "VASLAT").wrapObjectsToAdd(),
            (std::vector<int>{model.find_wrap_object("TibialPlateau"),
                              model.find_wrap_object("PelvicRing")}));
  EXPECT_EQ(muscle(model, "RF").wrapObjectsToAdd(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(muscle(test::shipped_model(), "RF").wrapObjectsToAdd().empty());
}

TEST(MuscleEditorWraps, AddingAWrapAppendsItWithTheTypedRangeAndMethod) {
  const Model& model = wrapped();
  QString error;
  const int plateau = model.find_wrap_object("TibialPlateau");
  const std::optional<Operation> op =
      muscle(model, "VASLAT").wrapAddition(plateau, 2, " 3 ", "", &error);
  ASSERT_TRUE(op) << error.toStdString();
  EXPECT_TRUE(error.isEmpty());
  const Model after = applied(*op);
  const Muscle& vaslat = after.muscles[after.find_muscle("VASLAT")];
  ASSERT_EQ(vaslat.wraps.size(), 3u);
  EXPECT_EQ(vaslat.wraps[2], (MuscleWrap{plateau, WrapMethod::Axial, 3, -1}));
  EXPECT_EQ(to_lua(after, *op),
            "m:add_wrap(\"VASLAT\", {object = \"TibialPlateau\", method = \"axial\", "
            "range = {3, -1}, position = 3})");

  const std::optional<Operation> whole = muscle(model, "RF").wrapAddition(0, 0, "", "", &error);
  ASSERT_TRUE(whole);
  EXPECT_EQ(applied(*whole).muscles[model.find_muscle("RF")].wraps.at(0),
            (MuscleWrap{0, WrapMethod::Hybrid, -1, -1}));
}

TEST(MuscleEditorWraps, RefusedAdditionsSayWhy) {
  const Model& model = wrapped();
  const MuscleEditorLogic rf = muscle(model, "RF");
  QString error;
  EXPECT_FALSE(rf.wrapAddition(-1, 0, "", "", &error));
  EXPECT_EQ(error, "Choose a wrap object to add");
  EXPECT_FALSE(rf.wrapAddition(0, 0, "two", "", &error));
  EXPECT_TRUE(error.startsWith("A range's points are whole numbers")) << error.toStdString();
  EXPECT_FALSE(rf.wrapAddition(0, 0, "1", "40", &error));
  EXPECT_TRUE(error.contains("is not within its points")) << error.toStdString();
  EXPECT_FALSE(rf.wrapAddition(0, 0, "3", "2", &error));
  EXPECT_TRUE(error.contains("with the first before the last")) << error.toStdString();
  EXPECT_FALSE(muscle(model, "MEDGAS").wrapAddition(0, 0, "", "", &error));
  EXPECT_TRUE(error.contains("already wraps over KneeCylinder")) << error.toStdString();
}

TEST(MuscleEditorWraps, RemovingTheSelectedWrap) {
  const Model& model = wrapped();
  QString error;
  const std::optional<Operation> op = muscle(model, "VASLAT").wrapRemoval(1, &error);
  ASSERT_TRUE(op);
  const Model after = applied(*op);
  const Muscle& vaslat = after.muscles[after.find_muscle("VASLAT")];
  ASSERT_EQ(vaslat.wraps.size(), 1u);
  EXPECT_EQ(vaslat.wraps[0].object, model.find_wrap_object("KneeCylinder"));
  EXPECT_FALSE(muscle(model, "VASLAT").wrapRemoval(-1, &error));
  EXPECT_EQ(error, "Select a wrap to remove");
  EXPECT_FALSE(muscle(model, "RF").wrapRemoval(0, &error));
}

}  // namespace
