// Bad input gives clear errors or warnings, never a crash, and never a
// half-written or clobbered file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "render/RenderTestSupport.h"

namespace reconsim::test {
namespace {

namespace fs = std::filesystem;

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_dir("reconsim_render_bad_input"); }
  void TearDown() override {
    std::error_code error;
    fs::permissions(dir_ / "locked", fs::perms::owner_all, error);
    fs::remove_all(dir_);
  }
  std::string message_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& error) {
      return error.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

TEST_F(BadInput, UnknownViewColorModeOrMuscle) {
  const std::string png = (dir_ / "x.png").string();
  auto render_with = [&](render::RenderOptions options) {
    return message_of([&] {
      render::render_image(render_model(), pose(render_model()), test_bone_model_folder(), options,
                           png);
    });
  };
  render::RenderOptions options = small_options();
  options.view = "frontal";
  EXPECT_NE(render_with(options).find("unknown view 'frontal'"), std::string::npos);
  options = small_options();
  options.color_by = "speed";
  EXPECT_NE(render_with(options).find("unknown color mode 'speed'"), std::string::npos);
  options = small_options();
  options.highlight = {"SOLEUS"};
  EXPECT_NE(render_with(options).find("unknown muscle 'SOLEUS' (did you mean 'SOL'?)"), std::string::npos);
  options = small_options();
  options.width = 9000;
  EXPECT_NE(render_with(options).find("out of range"), std::string::npos);
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(BadInput, UnwritableOutputPath) {
  const State state = pose(render_model());
  const std::string missing_folder = (dir_ / "no/such/folder/x.png").string();
  EXPECT_NE(message_of([&] {
              render::render_image(render_model(), state, test_bone_model_folder(), small_options(),
                                   missing_folder);
            }).find("does not exist"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              render::render_image(render_model(), state, test_bone_model_folder(), small_options(),
                                   dir_.string());
            }).find("is a folder"),
            std::string::npos);
  if (geteuid() != 0) {  // root writes anywhere
    fs::create_directories(dir_ / "locked");
    fs::permissions(dir_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_NE(message_of([&] {
                render::render_image(render_model(), state, test_bone_model_folder(),
                                     small_options(), (dir_ / "locked/x.png").string());
              }).find("not writable"),
              std::string::npos);
  }
}

TEST_F(BadInput, AnExistingImageIsReplacedWholeAndNoTemporaryFileIsLeft) {
  const std::string png = (dir_ / "out.png").string();
  std::ofstream(png) << "old";
  render::render_image(render_model(), pose(render_model()), test_bone_model_folder(),
                       small_options(), png);
  EXPECT_EQ(read_png(png).width, 320);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename(), "out.png") << "left behind: " << entry.path();
  }
}

TEST_F(BadInput, UnreadableOrMissingBonesWarnAndTheRestIsDrawn) {
  // A model folder whose femur is garbled and whose tibia is missing.
  const fs::path model = dir_ / "model";
  fs::create_directories(model / "bones");
  fs::copy(test_bone_model_folder(), model, fs::copy_options::recursive);
  std::ofstream(model / "bones/r_femur.asc") << "3 1\n0 0 0\n1 0 0\n0 1 zero\n3 1 2 3\n";
  fs::remove(model / "bones/r_tibia.asc");
  const std::string png = (dir_ / "partial.png").string();
  const render::RenderResult result = render::render_image(render_model(), pose(render_model()),
                                                           model.string(), small_options(), png);
  ASSERT_EQ(result.warnings.size(), 2u);
  const std::string femur = (model / "bones/r_femur.asc").string();
  EXPECT_EQ(result.warnings[0].rfind(femur + ":4:", 0), 0u) << result.warnings[0];
  EXPECT_NE(result.warnings[0].find("warning:"), std::string::npos);
  EXPECT_NE(result.warnings[0].find("femur drawn without it"), std::string::npos);
  EXPECT_NE(result.warnings[1].find("'bones/r_tibia' not found"), std::string::npos)
      << result.warnings[1];
  EXPECT_EQ(read_png(png).width, 320);
}

TEST_F(BadInput, APoseOfTheWrongSize) {
  State wrong;
  wrong.q = {0.0, 0.0};
  EXPECT_THROW(render::render_image(render_model(), wrong, test_bone_model_folder(),
                                    small_options(), (dir_ / "x.png").string()),
               std::invalid_argument);
}

TEST_F(BadInput, BadAnimations) {
  const State state = pose(render_model());
  render::AnimationOptions animation;
  animation.coordinate = "elbow";
  animation.to = -1;
  auto animate = [&] {
    return message_of([&] {
      render::render_animation(render_model(), state, test_bone_model_folder(), small_options(),
                               animation, (dir_ / "frames").string());
    });
  };
  EXPECT_NE(animate().find("unknown coordinate 'elbow'"), std::string::npos);
  animation.coordinate = "knee_angle";
  animation.frames = 1;
  EXPECT_NE(animate().find("frames"), std::string::npos);
  animation.frames = 3;
  animation.format = "gif";
  EXPECT_NE(animate().find("unknown format 'gif'"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
  animation.format = "png";
  std::ofstream(dir_ / "frames") << "a file, not a folder";
  EXPECT_NE(animate().find("cannot create the folder"), std::string::npos);
  animation.format = "ogv";
  EXPECT_NE(message_of([&] {
              render::render_animation(render_model(), state, test_bone_model_folder(),
                                       small_options(), animation,
                                       (dir_ / "no/such/folder/m.ogv").string());
            }).find("does not exist"),
            std::string::npos);
}

}  // namespace
}  // namespace reconsim::test
