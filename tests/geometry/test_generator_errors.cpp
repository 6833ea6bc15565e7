// Bad input to the surrogate-bone generator and its program: clear errors, no crash, and no
// file overwritten or half written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "SurrogateFixture.h"
#include "reconsim/geometry/SegmentLandmarks.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A closed tetrahedron stands in for a generated bone where only the writing is tested.
std::vector<SurrogateBone> tiny_bones() {
  BoneMesh tetra;
  tetra.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.polygons = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return {{"r_femur", "femur", tetra}, {"r_pat", "patella", tetra}};
}

class GeneratorErrors : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_dir("geometry_errors"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(GeneratorErrors, AModelLackingASegmentIsNamed) {
  Model model = test::shipped_model();
  model.segments[model.find_segment("talus")].name = "astragalus";
  try {
    make_surrogate_bones(model);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no segment 'talus'"), std::string::npos) << e.what();
  }
}

TEST_F(GeneratorErrors, AModelLackingAMusclePointTheShapesNeedIsNamed) {
  Model model = test::shipped_model();
  model.muscles[model.find_muscle("SAR")].name = "SARTORIUS";
  try {
    make_surrogate_bones(model);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("muscle 'SAR' on segment 'pelvis'"), std::string::npos)
        << e.what();
  }
}

TEST_F(GeneratorErrors, AModelLackingAJointIsNamed) {
  Model model = test::shipped_model();
  model.joints.erase(model.joints.begin() + model.find_joint("toe"));
  EXPECT_THROW(segment_landmarks(model, "toes").joint_with("calcn"), std::invalid_argument);
}

TEST_F(GeneratorErrors, ExistingFilesAreKeptWithoutOverwrite) {
  write_text(dir_ / "r_pat.asc", "keep me");
  try {
    write_surrogate_bones(tiny_bones(), dir_.string(), false);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("r_pat.asc"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(dir_ / "r_pat.asc"), "keep me");
  EXPECT_FALSE(fs::exists(dir_ / "r_femur.asc")) << "nothing is written when one file exists";
  // With overwrite, both are written.
  write_surrogate_bones(tiny_bones(), dir_.string(), true);
  EXPECT_EQ(read_text(dir_ / "r_pat.asc").rfind("NORM_ASCII\n4 4\n", 0), 0u);
  EXPECT_TRUE(fs::exists(dir_ / "r_femur.asc"));
}

TEST_F(GeneratorErrors, AnUnwritableFolderIsAClearError) {
  write_text(dir_ / "plain_file", "x");
  EXPECT_THROW(
      {
        try {
          write_surrogate_bones(tiny_bones(), (dir_ / "plain_file").string(), true);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("is not a folder"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
  EXPECT_THROW(
      {
        try {
          write_surrogate_bones(tiny_bones(), (dir_ / "plain_file" / "sub").string(), true);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("cannot create the folder"), std::string::npos)
              << e.what();
          throw;
        }
      },
      std::runtime_error);
  EXPECT_EQ(read_text(dir_ / "plain_file"), "x");
}

// The program, run as a user runs it: exit status and message; the files stay as they were.
int run(const std::string& arguments, const fs::path& output) {
  const std::string command = std::string("'") + RECONSIM_MAKE_BONES + "' " + arguments + " > '" +
                              output.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(GeneratorErrors, TheProgramRefusesToOverwriteWithoutForce) {
  write_text(dir_ / "sacrum.asc", "keep me");
  EXPECT_EQ(run("'" + dir_.string() + "'", dir_ / "log"), 1);
  const std::string log = read_text(dir_ / "log");
  EXPECT_NE(log.find("refusing to overwrite"), std::string::npos) << log;
  EXPECT_NE(log.find("--force"), std::string::npos) << log;
  EXPECT_EQ(read_text(dir_ / "sacrum.asc"), "keep me");
  EXPECT_FALSE(fs::exists(dir_ / "r_femur.asc"));
}

TEST_F(GeneratorErrors, TheProgramReportsABadModelAndBadArguments) {
  EXPECT_EQ(
      run("--model '" + (dir_ / "missing.jnt").string() + "' '" + (dir_ / "out").string() + "'",
          dir_ / "log"),
      1);
  EXPECT_NE(read_text(dir_ / "log").find("missing.jnt"), std::string::npos)
      << read_text(dir_ / "log");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  EXPECT_EQ(run("", dir_ / "log"), 2);
  EXPECT_NE(read_text(dir_ / "log").find("no output folder"), std::string::npos);
  EXPECT_EQ(run("--frobnicate x", dir_ / "log"), 2);
  EXPECT_NE(read_text(dir_ / "log").find("unknown option"), std::string::npos);
}

}  // namespace
}  // namespace reconsim
