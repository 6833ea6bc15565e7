// The joint editor's logic on the shipped 1990 model, without a window: the texts
// the editor shows, the operations typed values and knot edits become (checked by
// applying them), and typed values that are refused with a message.
#include <gtest/gtest.h>

#include <cmath>

#include "common/TestPaths.h"
#include "joint_editor/JointEditorLogic.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Units.h"

using namespace reconsim;
using namespace reconsim::joint_editor;

namespace {

const Model& shippedModel() {
  static const Model model = load_model(test::shipped_model_dir()).model;
  return model;
}

JointEditorLogic knee() {
  const int j = shippedModel().find_joint("knee");
  EXPECT_GE(j, 0);
  return JointEditorLogic(shippedModel(), j);
}

// The model with `op` applied (validated first, as the session does).
Model applied(const Operation& op) {
  Model model = shippedModel();
  apply_operation(model, shippedModel(), op);
  return model;
}

const Joint& kneeOf(const Model& model) {
  return model.joints[model.find_joint("knee")];
}

}  // namespace

TEST(JointEditorLogic, ShowsTheKneeAsTheJointFileHasIt) {
  const JointEditorLogic logic = knee();
  // segments femur tibia, order t r3 r1 r2, tx f5(knee_angle), ty f6, r3 f4.
  EXPECT_EQ(logic.summary().toStdString(), "femur \u2192 tibia, order t r3 r1 r2");
  EXPECT_EQ(logic.axisText(0, 0), QStringLiteral("1"));
  EXPECT_EQ(logic.axisText(0, 1), QStringLiteral("0"));
  EXPECT_TRUE(logic.isFunction({kTx, 0}));
  EXPECT_FALSE(logic.isFunction({kTz, 0}));
  EXPECT_FALSE(logic.isFunction({kTx, 1}));  // no second term
  EXPECT_FALSE(logic.isFunction({kDofCount, 0}));
  EXPECT_EQ(logic.firstFunction(), (DofTermIndex{kTx, 0}));
  EXPECT_EQ(logic.functionLabel({kTx, 0}), QStringLiteral("f5(knee_angle)"));
  EXPECT_EQ(logic.functionLabel({kR3, 0}), QStringLiteral("f4(knee_angle)"));
  EXPECT_EQ(logic.constantText({kTz, 0}), QStringLiteral("0"));
}

TEST(JointEditorLogic, JointWithoutFunctionsHasNoSpline) {
  // Every joint: a spline to show exactly when one of its terms is a function.
  const Model& model = shippedModel();
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const JointEditorLogic logic(model, j);
    bool any = false;
    for (int d = 0; d < kDofCount; ++d) {
      for (int t = 0; t < static_cast<int>(model.joints[j].dofs[d].terms.size()); ++t) {
        any = any || logic.isFunction({d, t});
      }
    }
    EXPECT_EQ(logic.firstFunction().valid(), any) << model.joints[j].name;
  }
}

TEST(JointEditorLogic, SplineAxesAreInDegreesAndMillimetres) {
  const JointEditorLogic logic = knee();
  const SplineAxes tx = logic.splineAxes({kTx, 0});
  EXPECT_DOUBLE_EQ(tx.x_scale, radians_to_degrees(1.0));  // knee_angle is rotational
  EXPECT_DOUBLE_EQ(tx.y_scale, 1000.0);                  // tx in millimetres
  EXPECT_EQ(tx.x_title, QStringLiteral("knee_angle (deg)"));
  EXPECT_EQ(tx.y_title, QStringLiteral("f5 tx (mm)"));
  const SplineAxes r3 = logic.splineAxes({kR3, 0});
  EXPECT_DOUBLE_EQ(r3.y_scale, radians_to_degrees(1.0));
  EXPECT_EQ(r3.y_title, QStringLiteral("f4 r3 (deg)"));

  const ScalarFunction& f5 = logic.function({kTx, 0}).curve;
  ASSERT_GE(f5.size(), 2u);
  EXPECT_EQ(logic.splineInfo({kTx, 0}, -1), QStringLiteral("f5: %1 knots").arg(f5.size()));
  EXPECT_EQ(logic.splineInfo({kTx, 0}, 0),
            QStringLiteral("knot 1: %1 deg, %2 mm")
                .arg(JointEditorLogic::shown(radians_to_degrees(f5.x()[0])),
                     JointEditorLogic::shown(f5.y()[0] * 1000.0)));
}

TEST(JointEditorLogic, MarkerIsTheCoordinateOfTheFunction) {
  const JointEditorLogic logic = knee();
  std::vector<double> q(shippedModel().coordinates.size(), 0.0);
  q[shippedModel().find_coordinate("knee_angle")] = -0.5;
  EXPECT_EQ(logic.markerValue({kTx, 0}, q), -0.5);
}

TEST(JointEditorLogic, TypedConstantBecomesSiOperation) {
  QString error;
  const std::optional<Operation> mm = knee().constantEdit({kTz, 0}, QStringLiteral(" 12.5 "), &error);
  ASSERT_TRUE(mm.has_value());
  EXPECT_TRUE(error.isEmpty());
  const auto& set = std::get<SetJointConstant>(*mm);
  EXPECT_EQ(set.joint, "knee");
  EXPECT_EQ(set.dof, kTz);
  EXPECT_EQ(set.term, 0);
  EXPECT_DOUBLE_EQ(set.value, 0.0125);  // metres
  EXPECT_DOUBLE_EQ(kneeOf(applied(*mm)).dofs[kTz].terms[0].constant, 0.0125);

  const std::optional<Operation> degrees = knee().constantEdit({kR1, 0}, QStringLiteral("10"), &error);
  ASSERT_TRUE(degrees.has_value());
  EXPECT_DOUBLE_EQ(std::get<SetJointConstant>(*degrees).value, degrees_to_radians(10.0));
}

TEST(JointEditorLogic, UnchangedConstantIsNoEdit) {
  QString error = QStringLiteral("stale");
  EXPECT_FALSE(knee().constantEdit({kTz, 0}, QStringLiteral("0"), &error).has_value());
  EXPECT_TRUE(error.isEmpty());
}

TEST(JointEditorLogic, ConstantThatIsNoNumberIsRefused) {
  QString error;
  EXPECT_FALSE(knee().constantEdit({kTz, 0}, QStringLiteral("abc"), &error).has_value());
  EXPECT_EQ(error, QStringLiteral("tz: \"abc\" is not a number"));
  EXPECT_FALSE(knee().constantEdit({kR2, 0}, QStringLiteral("inf"), &error).has_value());
  EXPECT_EQ(error, QStringLiteral("r2: \"inf\" is not a number"));
  EXPECT_FALSE(knee().constantEdit({kTz, 0}, QString(), &error).has_value());
  EXPECT_FALSE(error.isEmpty());
}

TEST(JointEditorLogic, TypedAxisIsStoredUnitLength) {
  QString error;
  const std::optional<Operation> edit =
      knee().axisEdit(0, {QStringLiteral("0"), QStringLiteral("3"), QStringLiteral("4")}, &error);
  ASSERT_TRUE(edit.has_value());
  EXPECT_TRUE(error.isEmpty());
  const auto& set = std::get<SetJointAxis>(*edit);
  EXPECT_EQ(set.axis, 0);
  EXPECT_EQ(set.direction, Eigen::Vector3d(0, 3, 4));
  const Eigen::Vector3d stored = kneeOf(applied(*edit)).axes[0];
  EXPECT_NEAR(stored.norm(), 1.0, 1e-15);
  EXPECT_NEAR(stored.y(), 0.6, 1e-15);
}

TEST(JointEditorLogic, AxisEditsAreRefusedOrIgnored) {
  QString error;
  EXPECT_FALSE(
      knee().axisEdit(1, {QStringLiteral("0"), QStringLiteral("y"), QStringLiteral("0")}, &error));
  EXPECT_EQ(error, QStringLiteral("axis2 y: \"y\" is not a number"));
  // As shown: nothing to do.
  EXPECT_FALSE(
      knee().axisEdit(2, {QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("1")}, &error));
  EXPECT_TRUE(error.isEmpty());
  // A zero axis becomes an operation that the model refuses with its reason.
  const std::optional<Operation> zero =
      knee().axisEdit(0, {QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("0")}, &error);
  ASSERT_TRUE(zero.has_value());
  EXPECT_THROW(validate(shippedModel(), shippedModel(), *zero), std::invalid_argument);
}

TEST(JointEditorLogic, KnotEditsNameTheFunction) {
  const JointEditorLogic logic = knee();
  const ScalarFunction& f5 = logic.function({kTx, 0}).curve;
  const Operation move = logic.moveKnot({kTx, 0}, 1, f5.x()[1], f5.y()[1] + 0.001);
  EXPECT_EQ(std::get<MoveFunctionPoint>(move).function, "f5");
  const Model moved = applied(move);
  EXPECT_DOUBLE_EQ(moved.functions[moved.find_function("f5")].curve.y()[1], f5.y()[1] + 0.001);

  // Past its neighbour the knot would make no function: refused.
  const Operation past = logic.moveKnot({kTx, 0}, 0, f5.x()[1] + 0.1, f5.y()[0]);
  EXPECT_THROW(validate(shippedModel(), shippedModel(), past), std::invalid_argument);

  const Model added = applied(logic.addKnot({kTx, 0}, 0.5 * (f5.x()[0] + f5.x()[1]), f5.y()[0]));
  EXPECT_EQ(added.functions[added.find_function("f5")].curve.size(), f5.size() + 1);
  const Model deleted = applied(logic.deleteKnot({kTx, 0}, 0));
  EXPECT_EQ(deleted.functions[deleted.find_function("f5")].curve.size(), f5.size() - 1);
}

TEST(JointEditorLogic, RevertRestoresTheJointAsLoaded) {
  QString error;
  Model edited = applied(*knee().constantEdit({kTz, 0}, QStringLiteral("5"), &error));
  const JointEditorLogic logic(edited, edited.find_joint("knee"));
  EXPECT_EQ(logic.constantText({kTz, 0}), QStringLiteral("5"));
  apply_operation(edited, shippedModel(), logic.revert());
  EXPECT_EQ(kneeOf(edited).dofs[kTz].terms[0].constant, 0.0);
}
