// `reconsim render` and `reconsim animate` run as a user runs them, on a machine
// with no display: the program must start and stop its own X server.
#ifdef RECONSIM_HAVE_RENDER

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/TestPaths.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian), or 0x0 when
// the file is not a PNG.
std::pair<std::uint32_t, std::uint32_t> png_size(const fs::path& path) {
  const std::string bytes = read_file(path);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
      bytes.compare(12, 4, "IHDR") != 0) {
    return {0, 0};
  }
  auto big_endian = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {big_endian(16), big_endian(20)};
}

// Processes whose environment holds `marker`: the program's Xvfb inherits the
// environment the test gives the program, so a leftover server would show here.
std::set<int> processes_with(const std::string& marker) {
  std::set<int> found;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (read_file(entry.path() / "environ").find(marker) != std::string::npos) {
      found.insert(std::stoi(name));
    }
  }
  return found;
}

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_dir("reconsim_render_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs reconsim without DISPLAY; returns its exit status, stderr in err_.
  int run_headless(const std::string& arguments) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string command = "env -u DISPLAY RECONSIM_TEST_MARKER=" + marker() + " '" +
                                RECONSIM_EXECUTABLE + "' " + arguments + " >/dev/null 2>'" +
                                err.string() + "' </dev/null";
    const int raw = std::system(command.c_str());
    err_ = read_file(err);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  std::string marker() const { return "render_cli_" + dir_.filename().string(); }

  fs::path dir_;
  std::string err_;
};

TEST_F(RenderCommand, WithNoDisplayWritesAPngOfTheRequestedSizeAndLeavesNoXServer) {
  const fs::path png = dir_ / "lateral.png";
  ASSERT_EQ(run_headless("render --view lateral --width 320 --height 200 --color-by force "
                         "--highlight TIBPOST --out '" + png.string() + "'"),
            0)
      << err_;
  EXPECT_EQ(png_size(png), std::make_pair(std::uint32_t{320}, std::uint32_t{200}));
  EXPECT_TRUE(processes_with(marker()).empty()) << "an Xvfb is still running";
}

TEST_F(RenderCommand, AnimateWritesNumberedFramesOfTheSweep) {
  const fs::path frames = dir_ / "knee";
  ASSERT_EQ(run_headless("animate --coordinate knee_angle --from 0 --to -90 --frames 3 --width 64 --height 48 "
                         "--out '" + frames.string() + "'"),
            0)
      << err_;
  EXPECT_EQ(png_size(frames / "frame_0000.png").first, 64u);
  EXPECT_EQ(png_size(frames / "frame_0002.png").second, 48u);
  EXPECT_FALSE(fs::exists(frames / "frame_0003.png"));
  EXPECT_NE(read_file(frames / "frame_0000.png"), read_file(frames / "frame_0002.png"));
  EXPECT_TRUE(processes_with(marker()).empty());
}

TEST_F(RenderCommand, BadArgumentsAreClearErrorsAndWriteNothing) {
  const fs::path png = dir_ / "bad.png";
  const std::string out = " --out '" + png.string() + "'";
  EXPECT_EQ(run_headless("render --view sideways" + out), 1);
  EXPECT_NE(err_.find("sideways"), std::string::npos) << err_;
  // --size is --width and --height now; for one version it still works, with a warning.
  EXPECT_EQ(run_headless("render --size 20x" + out), 1);
  EXPECT_NE(err_.find("WIDTHxHEIGHT"), std::string::npos) << err_;
  EXPECT_NE(err_.find("warning: --size is now --width and --height"), std::string::npos) << err_;
  EXPECT_EQ(run_headless("render --width 10 --height 10" + out), 1);
  EXPECT_NE(err_.find("out of range"), std::string::npos) << err_;
  EXPECT_EQ(run_headless("render --color-by mood" + out), 1);
  EXPECT_NE(err_.find("mood"), std::string::npos) << err_;
  EXPECT_EQ(run_headless("render --highlight NOPE" + out), 1);
  EXPECT_NE(err_.find("NOPE"), std::string::npos) << err_;
  EXPECT_EQ(run_headless("render --hide-wraps femur,tibai" + out), 1);
  EXPECT_NE(err_.find("hide_wraps: unknown segment 'tibai' (did you mean 'tibia'?)"),
            std::string::npos)
      << err_;
  EXPECT_EQ(run_headless("render --pose knee_angle=45" + out), 1);
  EXPECT_NE(err_.find("knee_angle"), std::string::npos) << err_;
  EXPECT_EQ(run_headless("render --out /nonexistent-folder/x.png"), 1);
  EXPECT_EQ(run_headless("animate --coordinate elbow --from 0 --to 1 --out '" +
                         (dir_ / "e").string() + "'"),
            1);
  EXPECT_NE(err_.find("elbow"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_TRUE(processes_with(marker()).empty());
}

// A script that operates and draws leaves the model's files as they were.
TEST_F(RenderCommand, AScriptThatOperatesAndRendersLeavesTheModelFilesUntouched) {
  // The program loads the copy beside it (build/share/reconsim), tests read the
  // source tree's: neither may change.
  const fs::path loaded = fs::path(RECONSIM_EXECUTABLE).parent_path().parent_path() /
                          "share/reconsim/models/lower_limb_1990";
  const std::string joints = read_file(test::shipped_joint_file());
  const std::string muscles = read_file(test::shipped_muscle_file());
  const std::string loaded_joints = read_file(loaded / "lower_limb_1990.jnt");
  const std::string loaded_muscles = read_file(loaded / "lower_limb_1990.msl");
  ASSERT_FALSE(loaded_joints.empty());
  const fs::path script = dir_ / "operate.lua";
  std::ofstream(script) << "local rs = require('reconsim')\n"
                           "local m = rs.load_default()\n"
                           "m:set{ankle_angle = 10}\n"
                           "m:lengthen_tendon('SOL', 0.02)\n"
                           "rs.render{model = m, file = arg[1] .. '/post.png', width = 64, "
                           "height = 48, color_by = 'force'}\n";
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run_headless("run '" + script.string() + "' --out '" + out.string() + "' -- '" +
                         out.string() + "'"),
            0)
      << err_;
  EXPECT_EQ(png_size(out / "post.png").first, 64u);
  EXPECT_EQ(read_file(test::shipped_joint_file()), joints);
  EXPECT_EQ(read_file(test::shipped_muscle_file()), muscles);
  EXPECT_EQ(read_file(loaded / "lower_limb_1990.jnt"), loaded_joints);
  EXPECT_EQ(read_file(loaded / "lower_limb_1990.msl"), loaded_muscles);
  EXPECT_TRUE(processes_with(marker()).empty());
}

}  // namespace
}  // namespace reconsim

#endif  // RECONSIM_HAVE_RENDER
