// `reconsim import` and `reconsim export`, and an .osim file as the
// MODEL of any command: run as a user runs them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/OsimReader.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out, err;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class OsimCommands : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_dir("reconsim_osim_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& arguments) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = std::string("'") + RECONSIM_EXECUTABLE + "' " + arguments + " >'" +
                                out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text(out), read_text(err)};
  }

  static fs::path gait2392() {
    return fs::path(RECONSIM_SHARED_DATA_DIR) / "opensim-models" / "gait2392_simbody.osim";
  }

  fs::path dir_;
};

TEST_F(OsimCommands, ExportWritesAnOsimThatReadsBackAndKeepsAnExistingFile) {
  const fs::path osim = dir_ / "lower_limb.osim";
  const Result r =
      run("export '" + test::shipped_joint_file() + "' --osim '" + osim.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const OsimImport back = import_osim(osim.string());
  EXPECT_EQ(back.loaded.model.muscles.size(),
            load_model(test::shipped_joint_file()).model.muscles.size());
  const std::string before = read_text(osim);
  const Result again =
      run("export '" + test::shipped_joint_file() + "' --osim '" + osim.string() + "'");
  EXPECT_NE(again.status, 0);
  EXPECT_NE(again.err.find("exists already"), std::string::npos) << again.err;
  EXPECT_EQ(read_text(osim), before);
  EXPECT_EQ(
      run("export '" + test::shipped_joint_file() + "' --osim '" + osim.string() + "' --force")
          .status,
      0);
}

TEST_F(OsimCommands, ImportWritesSimmFilesWithOpenSimNames) {
  if (!fs::exists(gait2392())) GTEST_SKIP() << gait2392() << " is absent";
  const Result r =
      run("import '" + gait2392().string() + "' --out '" + (dir_ / "gait").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << "wrap objects are reported";
  const Model model = load_model((dir_ / "gait" / "gait2392_simbody.jnt").string()).model;
  EXPECT_GE(model.find_coordinate("knee_angle_r"), 0);
  EXPECT_GE(model.find_muscle("soleus_r"), 0);
  EXPECT_EQ(model.muscles.size(), 92u);
}

TEST_F(OsimCommands, AnOsimFileIsTheModelOfOtherCommands) {
  if (!fs::exists(gait2392())) GTEST_SKIP() << gait2392() << " is absent";
  const Result r = run("info '" + gait2392().string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("knee_angle_r"), std::string::npos);
}

TEST_F(OsimCommands, BadInputGivesAClearError) {
  const Result not_osim =
      run("import '" + test::shipped_joint_file() + "' --out '" + (dir_ / "x").string() + "'");
  EXPECT_NE(not_osim.status, 0);
  EXPECT_NE(not_osim.err.find("not an OpenSim model"), std::string::npos) << not_osim.err;
  const fs::path broken = dir_ / "broken.osim";
  std::ofstream(broken) << "<OpenSimDocument Version=\"40000\">\n<Model name=\"m\">\n<BodySet>\n";
  const Result malformed =
      run("import '" + broken.string() + "' --out '" + (dir_ / "y").string() + "'");
  EXPECT_NE(malformed.status, 0);
  EXPECT_NE(malformed.err.find("broken.osim:"), std::string::npos) << malformed.err;
  EXPECT_FALSE(fs::exists(dir_ / "y"));
}

}  // namespace
}  // namespace reconsim

namespace reconsim {
namespace {

// The walk through the model it was recorded for: every column drives the
// coordinate of its name, all 92 muscles' lengths along the 211 frames, and a few
// rendered frames of the walk with OpenSim's own bones.
TEST_F(OsimCommands, TheWalkPlaysThroughGait2392) {
  const fs::path walk = gait2392().parent_path() / "subject01_walk1_ik.mot";
  if (!fs::exists(gait2392()) || !fs::exists(walk)) GTEST_SKIP() << "the OpenSim data is absent";
  const fs::path csv = dir_ / "walk.csv";
  const Result r = run("motion '" + gait2392().string() + "' '" + walk.string() +
                       "' --quantity muscle_tendon_length --csv '" + csv.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(read_text(csv));
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 92) << header.substr(0, 200);
  EXPECT_NE(header.find("soleus_r"), std::string::npos);
  int rows = 0;
  while (std::getline(lines, line)) {
    if (!line.empty()) ++rows;
  }
  EXPECT_EQ(rows, 211);
  const fs::path frames = dir_ / "frames";
  const Result a = run("animate '" + gait2392().string() + "' --motion '" + walk.string() +
                       "' --every 70 --out '" + frames.string() + "'");
  ASSERT_EQ(a.status, 0) << a.err;
  int pngs = 0;
  for (const auto& entry : fs::directory_iterator(frames)) {
    pngs += entry.path().extension() == ".png" ? 1 : 0;
  }
  EXPECT_EQ(pngs, 4);  // frames 0, 70, 140, 210
}

}  // namespace
}  // namespace reconsim
