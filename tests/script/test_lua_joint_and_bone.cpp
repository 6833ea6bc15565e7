// m:attach_point_to_bone and m:restore_joint against the C++ they bind: the same
// numbers as attach_point_to_bone on the bones io/SegmentSurface reads, and clear
// errors when a model's bone files are missing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/SegmentSurface.h"
#include "reconsim/script/ScriptRunner.h"
#include "reconsim/surgery/AttachToBone.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

class LuaJointAndBone : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_lua_joint_bone");
    options_.output_dir = (dir_ / "out").string();
    options_.default_model = test::shipped_model_dir();
    options_.read_dirs = {test::shipped_model_dir(), dir_.string()};
  }
  void TearDown() override { fs::remove_all(dir_); }

  ScriptResult run(const std::string& code) {
    const fs::path path = dir_ / "api.lua";
    std::ofstream(path) << code;
    return ScriptRunner(options_).run_file(path.string());
  }

  fs::path dir_;
  ScriptOptions options_;
};

std::string exact(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

TEST_F(LuaJointAndBone, AttachGivesTheNumbersOfTheCppFunction) {
  if (!fs::is_regular_file(test::shipped_model_dir() + "/bones/r_tibia.asc")) {
    GTEST_SKIP() << "the shipped bones are absent";
  }
  const Model model = load_model(test::shipped_model_dir()).model;
  const int sol = model.find_muscle("SOL");
  const int last = static_cast<int>(model.muscles[sol].points.size()) - 1;
  const std::vector<BoneMesh> bones =
      read_segment_bones(model, model.muscles[sol].points[last].segment,
                         bone_folders(test::shipped_model_dir(), model.bone_path));
  const MovePathPoint expected = attach_point_to_bone(model, bones, "SOL", last);
  const std::string k = std::to_string(last + 1);
  const ScriptResult r =
      run("local m = require('reconsim').load_default()\n"
          "local p = m:attach_point_to_bone('SOL', " +
          k +
          ")\n"
          "assert(p[1] == " +
          exact(expected.position.x()) + " and p[2] == " + exact(expected.position.y()) +
          " and p[3] == " + exact(expected.position.z()) +
          ", string.format('%.17g %.17g %.17g', p[1], p[2], p[3]))\n"
          "assert(m:procedure():find('m:move_point(\"SOL\", " +
          k + ", {', 1, true))\n");
  EXPECT_TRUE(r.ok) << r.error;
}

TEST_F(LuaJointAndBone, AModelWithoutItsBoneFilesSaysWhichIsMissing) {
  const fs::path copy = dir_ / "model";
  fs::create_directories(copy);
  fs::copy_file(test::shipped_joint_file(), copy / "lower_limb_1990.jnt");
  fs::copy_file(test::shipped_muscle_file(), copy / "lower_limb_1990.msl");
  const ScriptResult r =
      run("local m = require('reconsim').load('" + (copy / "lower_limb_1990.jnt").string() +
          "')\n"
          "local before = m:procedure()\n"
          "local ok, message = pcall(m.attach_point_to_bone, m, 'SOL', 1)\n"
          "assert(not ok)\n"
          "assert(m:procedure() == before, 'a failed attach is no edit')\n"
          "error(message)\n");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("bone file bones/"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("was not found (looked in " + copy.string()), std::string::npos)
      << r.error;
}

TEST_F(LuaJointAndBone, RestoreJointIsAnUndoableOperation) {
  const ScriptResult r =
      run("local m = require('reconsim').load_default()\n"
          "m:set_joint_axis('ankle', 'r3', {0, 0, 1})\n"
          "local arm = m:muscle('SOL'):moment_arm('ankle_angle')\n"
          "m:restore_joint('ankle')\n"
          "local restored = m:muscle('SOL'):moment_arm('ankle_angle')\n"
          "assert(restored ~= arm)\n"
          "assert(restored == "
          "require('reconsim').load_default():muscle('SOL'):moment_arm('ankle_angle'))\n"
          "m:undo()\n"
          "assert(m:muscle('SOL'):moment_arm('ankle_angle') == arm)\n"
          "local ok, message = pcall(m.restore_joint, m, 'nope')\n"
          "assert(not ok and message:find(\"unknown joint 'nope'\", 1, true), message)\n");
  EXPECT_TRUE(r.ok) << r.error;
}

}  // namespace
}  // namespace reconsim
