// Each surgical operation's effect on the shipped model, its Lua line, and the
// rejection of bad arguments with the model left unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"
#include "surgery/SurgeryFixture.h"

namespace reconsim {
namespace {

using test::model_differences;
using test::shipped_model;

class Operations : public ::testing::Test {
 protected:
  SurgerySession session{shipped_model()};
  const Model& model() const { return session.model(); }
  int muscle(const char* name) const {
    const int m = model().find_muscle(name);
    EXPECT_GE(m, 0) << name;
    return m;
  }
  double parameter(const char* name, MuscleParameter p) const {
    return model().parameter(muscle(name), p);
  }
  std::string last_line() const {
    const std::string text = session.procedure();
    const std::size_t end = text.find_last_of('\n');
    const std::size_t begin = text.find_last_of('\n', end - 1);
    return text.substr(begin + 1, end - begin - 1);
  }
};

TEST_F(Operations, LengtheningTheSoleusTendonOneCentimetreAddsExactly001) {
  const double before = parameter("SOL", MuscleParameter::TendonSlackLength);
  session.apply(ChangeTendonLength{"SOL", 0.01});
  EXPECT_EQ(parameter("SOL", MuscleParameter::TendonSlackLength), before + 0.01);
  EXPECT_EQ(last_line(), "m:lengthen_tendon(\"SOL\", 0.01)");
  session.apply(ChangeTendonLength{"SOL", -0.02});
  EXPECT_EQ(parameter("SOL", MuscleParameter::TendonSlackLength), before + 0.01 - 0.02);
  EXPECT_EQ(last_line(), "m:shorten_tendon(\"SOL\", 0.02)");
}

TEST_F(Operations, TendonChangesByPercent) {
  const double before = parameter("MEDGAS", MuscleParameter::TendonSlackLength);
  session.apply(ChangeTendonLength{"MEDGAS", 5, LengthUnit::Percent});
  EXPECT_EQ(parameter("MEDGAS", MuscleParameter::TendonSlackLength), before * 1.05);
  EXPECT_EQ(last_line(), "m:lengthen_tendon_percent(\"MEDGAS\", 5)");
  session.apply(ChangeTendonLength{"MEDGAS", -5, LengthUnit::Percent});
  EXPECT_EQ(last_line(), "m:shorten_tendon_percent(\"MEDGAS\", 5)");
  EXPECT_DOUBLE_EQ(parameter("MEDGAS", MuscleParameter::TendonSlackLength),
                   before * 1.05 * 0.95);
}

TEST_F(Operations, FiberLengthAdaptation) {
  const double before = parameter("SOL", MuscleParameter::OptimalFiberLength);
  session.apply(ChangeFiberLength{"SOL", -0.005});
  EXPECT_EQ(parameter("SOL", MuscleParameter::OptimalFiberLength), before - 0.005);
  EXPECT_EQ(last_line(), "m:change_fiber_length(\"SOL\", -0.005)");
  session.apply(ChangeFiberLength{"SOL", -10, LengthUnit::Percent});
  EXPECT_EQ(parameter("SOL", MuscleParameter::OptimalFiberLength), (before - 0.005) * 0.9);
  EXPECT_EQ(last_line(), "m:change_fiber_length_percent(\"SOL\", -10)");
}

TEST_F(Operations, SetsEveryMuscleParameter) {
  session.apply(SetMuscleParameter{"SOL", MuscleParameter::MaxForce, 4000});
  EXPECT_EQ(last_line(), "m:muscle(\"SOL\").max_force = 4000");
  session.apply(SetMuscleParameter{"SOL", MuscleParameter::OptimalFiberLength, 0.025});
  session.apply(SetMuscleParameter{"SOL", MuscleParameter::TendonSlackLength, 0.27});
  session.apply(
      SetMuscleParameter{"SOL", MuscleParameter::PennationAngle, degrees_to_radians(20)});
  EXPECT_EQ(last_line(), "m:muscle(\"SOL\").pennation_angle = 20");
  session.apply(SetMuscleParameter{"SOL", MuscleParameter::Activation, 0.5});
  EXPECT_EQ(last_line(), "m:muscle(\"SOL\").activation = 0.5");
  EXPECT_EQ(parameter("SOL", MuscleParameter::MaxForce), 4000);
  EXPECT_EQ(parameter("SOL", MuscleParameter::OptimalFiberLength), 0.025);
  EXPECT_EQ(parameter("SOL", MuscleParameter::TendonSlackLength), 0.27);
  EXPECT_EQ(parameter("SOL", MuscleParameter::PennationAngle), degrees_to_radians(20));
  EXPECT_EQ(parameter("SOL", MuscleParameter::Activation), 0.5);
}

TEST_F(Operations, ATenotomizedMuscleCarriesNoForceButKeepsItsPath) {
  const int gra = muscle("GRA");
  const int knee = model().find_coordinate("knee_angle");
  State intact(model());
  intact.q[knee] = degrees_to_radians(-40);
  evaluate_pose(model(), intact);
  ASSERT_GT(intact.muscles[gra].tendon_force, 0.0);

  session.apply(Tenotomy{"GRA"});
  EXPECT_EQ(last_line(), "m:tenotomy(\"GRA\")");
  State cut(model());
  cut.q = intact.q;
  evaluate_pose(model(), cut);
  EXPECT_EQ(cut.muscles[gra].tendon_force, 0.0);
  EXPECT_EQ(cut.muscles[gra].active_fiber_force, 0.0);
  EXPECT_EQ(cut.muscles[gra].passive_fiber_force, 0.0);
  EXPECT_EQ(muscle_moment(cut, gra, knee), 0.0);
  EXPECT_EQ(cut.muscles[gra].muscle_tendon_length, intact.muscles[gra].muscle_tendon_length);
  for (std::size_t c = 0; c < cut.q.size(); ++c) {
    EXPECT_EQ(cut.moment_arm(gra, c), intact.moment_arm(gra, c));
  }
  for (std::size_t m = 0; m < model().muscles.size(); ++m) {
    if (static_cast<int>(m) == gra) continue;
    EXPECT_EQ(cut.muscles[m].tendon_force, intact.muscles[m].tendon_force);
  }

  session.apply(Tenotomy{"GRA", false});
  EXPECT_EQ(last_line(), "m:reverse_tenotomy(\"GRA\")");
  State repaired(model());
  repaired.q = intact.q;
  evaluate_pose(model(), repaired);
  EXPECT_EQ(repaired.muscles[gra].tendon_force, intact.muscles[gra].tendon_force);
}

TEST_F(Operations, TransferMovesTheInsertion) {
  const int tp = muscle("TIBPOST");
  const Muscle before = model().muscles[tp];
  session.apply(TendonTransfer{"TIBPOST", "calcn", {}, {Eigen::Vector3d(0.12, 0.02, 0.0)}});
  EXPECT_EQ(last_line(), "m:transfer(\"TIBPOST\", {segment = \"calcn\", point = {0.12, 0.02, 0}})");
  const Muscle& after = model().muscles[tp];
  ASSERT_EQ(after.points.size(), before.points.size());
  EXPECT_EQ(after.points.back().segment, model().find_segment("calcn"));
  EXPECT_EQ(after.points.back().position, Eigen::Vector3d(0.12, 0.02, 0.0));
  for (std::size_t i = 0; i + 1 < before.points.size(); ++i) {
    EXPECT_TRUE(after.points[i] == before.points[i]) << i;
  }
}

TEST_F(Operations, TransferMovesAGivenSetOfPoints) {
  const int tp = muscle("TIBPOST");
  const Muscle before = model().muscles[tp];
  session.apply(TendonTransfer{"TIBPOST", "toes", {2, 3},
                               {Eigen::Vector3d(0.01, 0.0, 0.0), Eigen::Vector3d(0.03, 0.0, 0.0)}});
  EXPECT_EQ(last_line(),
            "m:transfer(\"TIBPOST\", {segment = \"toes\", points = {3, 4}, positions = "
            "{{0.01, 0, 0}, {0.03, 0, 0}}})");
  const Muscle& after = model().muscles[tp];
  const int toes = model().find_segment("toes");
  EXPECT_EQ(after.points[2].segment, toes);
  EXPECT_EQ(after.points[3].segment, toes);
  EXPECT_EQ(after.points[2].position, Eigen::Vector3d(0.01, 0.0, 0.0));
  EXPECT_EQ(after.points[3].position, Eigen::Vector3d(0.03, 0.0, 0.0));
  EXPECT_TRUE(after.points[0] == before.points[0]);
  EXPECT_TRUE(after.points[1] == before.points[1]);
}

TEST_F(Operations, PathPointEdits) {
  const int sol = muscle("SOL");
  const int tibia = model().find_segment("tibia");
  const int femur = model().find_segment("femur");
  session.apply(AddPathPoint{"SOL", 1, "tibia", Eigen::Vector3d(0.01, -0.3, 0.0)});
  EXPECT_EQ(last_line(), "m:add_point(\"SOL\", 2, {segment = \"tibia\", point = {0.01, -0.3, 0}})");
  ASSERT_EQ(model().muscles[sol].points.size(), 3u);
  EXPECT_EQ(model().muscles[sol].points[1].segment, tibia);
  EXPECT_EQ(model().muscles[sol].points[1].position, Eigen::Vector3d(0.01, -0.3, 0.0));

  session.apply(MovePathPoint{"SOL", 1, Eigen::Vector3d(0.02, -0.25, 0.001)});
  EXPECT_EQ(last_line(), "m:move_point(\"SOL\", 2, {0.02, -0.25, 0.001})");
  EXPECT_EQ(model().muscles[sol].points[1].position, Eigen::Vector3d(0.02, -0.25, 0.001));

  session.apply(SetPointSegment{"SOL", 1, "femur"});
  EXPECT_EQ(last_line(), "m:set_point_segment(\"SOL\", 2, \"femur\")");
  EXPECT_EQ(model().muscles[sol].points[1].segment, femur);
  EXPECT_EQ(model().muscles[sol].points[1].position, Eigen::Vector3d(0.02, -0.25, 0.001));

  const int knee = model().find_coordinate("knee_angle");
  session.apply(SetPointRange{"SOL", 1, "knee_angle", degrees_to_radians(-120),
                              degrees_to_radians(-10)});
  EXPECT_EQ(last_line(), "m:set_point_range(\"SOL\", 2, \"knee_angle\", -120, -10)");
  ASSERT_EQ(model().muscles[sol].points[1].ranges.size(), 1u);
  EXPECT_TRUE(model().muscles[sol].points[1].ranges[0] ==
              (CoordinateRange{knee, degrees_to_radians(-120), degrees_to_radians(-10)}));
  session.apply(SetPointRange{"SOL", 1, "knee_angle", degrees_to_radians(-100), 0.0});
  ASSERT_EQ(model().muscles[sol].points[1].ranges.size(), 1u);  // replaced, not added
  EXPECT_EQ(model().muscles[sol].points[1].ranges[0].min, degrees_to_radians(-100));

  session.apply(ClearPointRange{"SOL", 1, "knee_angle"});
  EXPECT_EQ(last_line(), "m:clear_point_range(\"SOL\", 2, \"knee_angle\")");
  EXPECT_TRUE(model().muscles[sol].points[1].ranges.empty());

  session.apply(DeletePathPoint{"SOL", 1});
  EXPECT_EQ(last_line(), "m:delete_point(\"SOL\", 2)");
  EXPECT_TRUE(model().muscles[sol].points == shipped_model().muscles[sol].points);
}

TEST_F(Operations, ClearAllRangesOfAPoint) {
  const int rf = muscle("RF");
  ASSERT_FALSE(model().muscles[rf].points[1].ranges.empty());
  session.apply(ClearPointRange{"RF", 1, ""});
  EXPECT_EQ(last_line(), "m:clear_point_range(\"RF\", 2)");
  EXPECT_TRUE(model().muscles[rf].points[1].ranges.empty());
}

TEST_F(Operations, RestoreMuscleGivesBackTheLoadedDefinition) {
  const int sol = muscle("SOL");
  session.apply(ChangeTendonLength{"SOL", 0.01});
  session.apply(Tenotomy{"SOL"});
  session.apply(TendonTransfer{"SOL", "toes", {}, {Eigen::Vector3d(0.05, 0.0, 0.0)}});
  session.apply(RestoreMuscle{"SOL"});
  EXPECT_EQ(last_line(), "m:restore_muscle(\"SOL\")");
  EXPECT_TRUE(model_differences(model(), shipped_model()).empty());
  EXPECT_FALSE(model().muscles[sol].tenotomized);
  EXPECT_EQ(session.operations().size(), 4u);  // restoring is itself an operation
}

TEST_F(Operations, KinematicFunctionEdits) {
  const int f = model().find_function("f5");
  ASSERT_GE(f, 0);
  const ScalarFunction before = model().functions[f].curve;
  const double x = (before.x()[0] + before.x()[1]) / 2;
  session.apply(AddFunctionPoint{"f5", x, 0.001});
  EXPECT_EQ(model().functions[f].curve.size(), before.size() + 1);
  EXPECT_EQ(model().functions[f].curve.x()[1], x);
  EXPECT_EQ(model().functions[f].curve.y()[1], 0.001);
  session.apply(MoveFunctionPoint{"f5", 1, x, 0.002});
  EXPECT_EQ(last_line(), "m:move_function_point(\"f5\", 2, " + lua_number(x) + ", 0.002)");
  EXPECT_EQ(model().functions[f].curve.y()[1], 0.002);
  session.apply(DeleteFunctionPoint{"f5", 1});
  EXPECT_EQ(last_line(), "m:delete_function_point(\"f5\", 2)");
  EXPECT_TRUE(model().functions[f].curve == before);
}

TEST_F(Operations, JointConstantAndAxis) {
  const int hip = model().find_joint("hip");
  session.apply(SetJointConstant{"hip", kTx, 0, -0.07});
  EXPECT_EQ(last_line(), "m:set_joint_constant(\"hip\", \"tx\", 1, -0.07)");
  EXPECT_EQ(model().joints[hip].dofs[kTx].terms[0].constant, -0.07);
  const int knee = model().find_joint("knee");
  session.apply(SetJointConstant{"knee", kR1, 0, degrees_to_radians(3)});
  EXPECT_EQ(last_line(), "m:set_joint_constant(\"knee\", \"r1\", 1, 3)");
  EXPECT_EQ(model().joints[knee].dofs[kR1].terms[0].constant, degrees_to_radians(3));

  const int ankle = model().find_joint("ankle");
  session.apply(SetJointAxis{"ankle", 2, Eigen::Vector3d(0, 0, 2)});
  EXPECT_EQ(last_line(), "m:set_joint_axis(\"ankle\", \"r3\", {0, 0, 2})");
  EXPECT_EQ(model().joints[ankle].axes[2], Eigen::Vector3d(0, 0, 1));
  session.apply(SetJointAxis{"ankle", 0, Eigen::Vector3d(1, 1, 0)});
  EXPECT_NEAR(model().joints[ankle].axes[0].norm(), 1.0, 1e-15);
}

TEST_F(Operations, ProcedureIsAHeaderAndOneLinePerOperation) {
  session.apply(ChangeTendonLength{"SOL", 0.01});
  session.apply(TendonTransfer{"TIBPOST", "calcn", {}, {Eigen::Vector3d(0.12, 0.02, 0.0)}});
  session.apply(Tenotomy{"GRA"});
  session.undo();
  EXPECT_EQ(session.procedure(),
            "-- ReconSim procedure on model \"" + shipped_model().name + "\" (2 operations)\n"
            "m:lengthen_tendon(\"SOL\", 0.01)\n"
            "m:transfer(\"TIBPOST\", {segment = \"calcn\", point = {0.12, 0.02, 0}})\n");
}

// ---------------------------------------------------------------------------
// Bad arguments: std::invalid_argument, the model untouched, nothing recorded.

struct BadCase {
  const char* what;
  Operation op;
};

TEST_F(Operations, BadArgumentsAreRejectedAndLeaveTheModelUnchanged) {
  const Eigen::Vector3d p(0.01, 0.02, 0.03);
  const double nan = std::nan("");
  const std::vector<BadCase> cases = {
      {"unknown muscle", ChangeTendonLength{"NOPE", 0.01}},
      {"tendon shortened to zero", ChangeTendonLength{"SOL", -0.268}},
      {"tendon shortened by 100%", ChangeTendonLength{"SOL", -100, LengthUnit::Percent}},
      {"not finite change", ChangeTendonLength{"SOL", nan}},
      {"fibers to negative", ChangeFiberLength{"SOL", -0.05}},
      {"negative max force", SetMuscleParameter{"SOL", MuscleParameter::MaxForce, -1}},
      {"zero fiber length", SetMuscleParameter{"SOL", MuscleParameter::OptimalFiberLength, 0}},
      {"negative slack length", SetMuscleParameter{"SOL", MuscleParameter::TendonSlackLength, -0.1}},
      {"activation above 1", SetMuscleParameter{"SOL", MuscleParameter::Activation, 1.5}},
      {"activation below 0", SetMuscleParameter{"SOL", MuscleParameter::Activation, -0.1}},
      {"pennation 90 degrees",
       SetMuscleParameter{"SOL", MuscleParameter::PennationAngle, degrees_to_radians(90)}},
      {"negative pennation", SetMuscleParameter{"SOL", MuscleParameter::PennationAngle, -0.01}},
      {"nan parameter", SetMuscleParameter{"SOL", MuscleParameter::MaxForce, nan}},
      {"repair an intact muscle", Tenotomy{"SOL", false}},
      {"unknown muscle tenotomy", Tenotomy{"NOPE"}},
      {"add point past the end", AddPathPoint{"SOL", 3, "tibia", p}},
      {"add point at -1", AddPathPoint{"SOL", -1, "tibia", p}},
      {"add point unknown segment", AddPathPoint{"SOL", 1, "humerus", p}},
      {"add point not finite", AddPathPoint{"SOL", 1, "tibia", Eigen::Vector3d(nan, 0, 0)}},
      {"move unknown point", MovePathPoint{"SOL", 2, p}},
      {"delete below 2 points", DeletePathPoint{"SOL", 0}},
      {"delete unknown point", DeletePathPoint{"TIBPOST", 4}},
      {"delete leaving a ranged end", DeletePathPoint{"RF", 2}},
      {"segment of unknown point", SetPointSegment{"SOL", 5, "tibia"}},
      {"unknown segment", SetPointSegment{"SOL", 0, "humerus"}},
      {"range on an end", SetPointRange{"TIBPOST", 0, "knee_angle", -1, 0}},
      {"range min above max", SetPointRange{"TIBPOST", 1, "knee_angle", 0, -1}},
      {"range unknown coordinate", SetPointRange{"TIBPOST", 1, "elbow", -1, 0}},
      {"clear a range that is not there", ClearPointRange{"TIBPOST", 1, "knee_angle"}},
      {"clear unknown point", ClearPointRange{"TIBPOST", 9, ""}},
      {"transfer unknown segment", TendonTransfer{"TIBPOST", "humerus", {}, {p}}},
      {"transfer without a position", TendonTransfer{"TIBPOST", "calcn", {}, {}}},
      {"transfer unknown point", TendonTransfer{"TIBPOST", "calcn", {7}, {p}}},
      {"transfer a point twice", TendonTransfer{"TIBPOST", "calcn", {2, 2}, {p, p}}},
      {"transfer positions mismatch", TendonTransfer{"TIBPOST", "calcn", {2, 3}, {p}}},
      {"restore unknown muscle", RestoreMuscle{"NOPE"}},
      {"unknown function", MoveFunctionPoint{"f99", 0, 0, 0}},
      {"function point index", MoveFunctionPoint{"f5", 99, 0, 0}},
      {"function x no longer increasing", MoveFunctionPoint{"f5", 0, 100, 0}},
      {"function point at an existing x",
       AddFunctionPoint{"f5", shipped_model().functions[shipped_model().find_function("f5")]
                                  .curve.x()[0], 0}},
      {"function point nan", AddFunctionPoint{"f5", nan, 0}},
      {"delete unknown function point", DeleteFunctionPoint{"f5", -1}},
      {"unknown joint", SetJointConstant{"elbow", kTx, 0, 0}},
      {"joint term is a function", SetJointConstant{"knee", kTx, 0, 0}},
      {"joint term index", SetJointConstant{"hip", kTx, 1, 0}},
      {"joint dof index", SetJointConstant{"hip", 6, 0, 0}},
      {"joint constant nan", SetJointConstant{"hip", kTx, 0, nan}},
      {"zero axis", SetJointAxis{"ankle", 0, Eigen::Vector3d::Zero()}},
      {"axis index", SetJointAxis{"ankle", 3, Eigen::Vector3d::UnitX()}},
      {"axis not finite", SetJointAxis{"ankle", 0, Eigen::Vector3d(nan, 0, 1)}},
      {"unknown coordinate", SetCoordinate{"elbow_flexion", 0}},
      {"coordinate beyond its range", SetCoordinate{"knee_angle", degrees_to_radians(20)}},
      {"coordinate nan", SetCoordinate{"knee_angle", nan}},
      {"remove unknown muscle", RemoveMuscle{"NOPE"}},
  };
  for (const BadCase& c : cases) {
    try {
      session.apply(c.op);
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_FALSE(std::string(e.what()).empty()) << c.what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.what << ": threw another type: " << e.what();
    }
    EXPECT_TRUE(model_differences(model(), shipped_model()).empty()) << c.what;
    EXPECT_FALSE(session.can_undo()) << c.what;
  }
}

TEST_F(Operations, SettingACoordinatePosesTheModelAndUndoes) {
  const int knee = model().find_coordinate("knee_angle");
  const double before = model().coordinates[knee].default_value;
  session.apply(SetCoordinate{"knee_angle", degrees_to_radians(-30)});
  EXPECT_EQ(model().coordinates[knee].default_value, degrees_to_radians(-30));
  EXPECT_EQ(last_line(), "m:set_coordinate(\"knee_angle\", -30)");
  // A State made from the model starts in that pose.
  EXPECT_EQ(State(model()).q[knee], degrees_to_radians(-30));
  session.undo();
  EXPECT_EQ(model().coordinates[knee].default_value, before);
  EXPECT_TRUE(model_differences(model(), shipped_model()).empty());
}

TEST_F(Operations, RemovingAMuscleTakesItOutOfItsGroupsAndUndoPutsItBack) {
  const int count = static_cast<int>(model().muscles.size());
  const auto in_group = [&](const char* group, const char* name) {
    const int g = model().find_group(group);
    if (g < 0) return false;
    for (int m : model().groups[g].muscles) {
      if (model().muscles[m].name == name) return true;
    }
    return false;
  };
  ASSERT_TRUE(in_group("knee_bend", "GRA"));
  session.apply(RemoveMuscle{"GRA"});
  EXPECT_EQ(static_cast<int>(model().muscles.size()), count - 1);
  EXPECT_LT(model().find_muscle("GRA"), 0);
  EXPECT_FALSE(in_group("knee_bend", "GRA"));
  EXPECT_TRUE(in_group("knee_bend", "SEMITEN"));  // indices after it still right
  EXPECT_EQ(last_line(), "m:remove_muscle(\"GRA\")");
  // The rest of the model evaluates as before.
  State state(model());
  evaluate_pose(model(), state);
  EXPECT_EQ(state.muscles.size(), model().muscles.size());
  EXPECT_THROW(session.apply(MovePathPoint{"GRA", 0, Eigen::Vector3d::Zero()}),
               std::invalid_argument);
  session.undo();
  EXPECT_TRUE(model_differences(model(), shipped_model()).empty());
  EXPECT_TRUE(in_group("knee_bend", "GRA"));
}

TEST_F(Operations, RejectedMessagesNameTheProblem) {
  try {
    session.apply(ChangeTendonLength{"NOPE", 0.01});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown muscle 'NOPE'");
  }
  try {
    session.apply(SetMuscleParameter{"SOL", MuscleParameter::Activation, 1.5});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "activation must be in [0, 1] (got 1.5)");
  }
}

TEST_F(Operations, CuttingTwiceIsRejected) {
  session.apply(Tenotomy{"GRA"});
  const Model cut = model();
  EXPECT_THROW(session.apply(Tenotomy{"GRA"}), std::invalid_argument);
  EXPECT_TRUE(model_differences(model(), cut).empty());
}

TEST_F(Operations, UndoAndRedoWithNothingLeftThrowLogicError) {
  EXPECT_FALSE(session.can_undo());
  EXPECT_FALSE(session.can_redo());
  EXPECT_THROW(session.undo(), std::logic_error);
  EXPECT_THROW(session.redo(), std::logic_error);
}

TEST_F(Operations, ANewApplyAfterUndoClearsRedo) {
  session.apply(ChangeTendonLength{"SOL", 0.01});
  session.undo();
  EXPECT_TRUE(session.can_redo());
  session.apply(Tenotomy{"GRA"});
  EXPECT_FALSE(session.can_redo());
  EXPECT_EQ(session.operations().size(), 1u);
}

// ---------------------------------------------------------------------------
// The numbers of the Lua text read back exactly.

TEST(ProcedureNumbers, ShortestRoundTrip) {
  EXPECT_EQ(lua_number(0.01), "0.01");
  EXPECT_EQ(lua_number(4000), "4000");
  EXPECT_EQ(lua_number(1e-7), "1e-07");
  EXPECT_EQ(lua_number(0.0), "0");
  EXPECT_EQ(lua_number(-0.0), "-0.0");
  EXPECT_EQ(lua_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(lua_number(-0.0707), "-0.0707");
  EXPECT_EQ(lua_number(123456.5), "123456.5");
  EXPECT_EQ(lua_number(1e300), "1e+300");
  EXPECT_EQ(lua_number(0.00012), "0.00012");
  EXPECT_EQ(lua_number(2839), "2839");
  EXPECT_EQ(lua_degrees(degrees_to_radians(25)), "25");
  EXPECT_EQ(lua_degrees(degrees_to_radians(-83.651838089100195)), "-83.6518380891002");
  std::uint64_t seed = 12345;
  auto next = [&] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  for (int i = 0; i < 5000; ++i) {
    const double v = (next() - 0.5) * std::pow(10.0, std::floor(next() * 12) - 6);
    EXPECT_EQ(std::strtod(lua_number(v).c_str(), nullptr), v) << lua_number(v);
    const double wide = std::ldexp(next() - 0.5, static_cast<int>(next() * 2000) - 1000);
    EXPECT_EQ(std::strtod(lua_number(wide).c_str(), nullptr), wide) << lua_number(wide);
    const double radians = degrees_to_radians((next() - 0.5) * 360);
    EXPECT_EQ(degrees_to_radians(std::strtod(lua_degrees(radians).c_str(), nullptr)), radians)
        << lua_degrees(radians);
  }
}

}  // namespace
}  // namespace reconsim
