// Coordinate sweeps as numbered PNG frames and as an Ogg Theora movie.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/RenderTestSupport.h"

namespace reconsim::test {
namespace {

namespace fs = std::filesystem;

class Animation : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_dir("reconsim_render_animation"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Animation, KneeSweepAsNumberedFrames) {
  render::AnimationOptions animation;
  animation.coordinate = "knee_angle";
  animation.from = 0.0;
  animation.to = degrees(-90);
  animation.frames = 4;
  render::RenderOptions options = small_options();
  options.view = "lateral";
  const fs::path out = dir_ / "knee";
  const render::RenderResult result =
      render::render_animation(render_model(), pose(render_model()), test_bone_model_folder(),
                               options, animation, out.string());
  ASSERT_EQ(result.files.size(), 4u);
  EXPECT_EQ(result.files[0], (out / "frame_0000.png").string());
  EXPECT_EQ(result.files[3], (out / "frame_0003.png").string());
  std::vector<Image> frames;
  for (const std::string& f : result.files) frames.push_back(read_png(f));
  for (const Image& frame : frames) {
    EXPECT_EQ(frame.width, 320);
    EXPECT_EQ(frame.height, 240);
  }
  EXPECT_NE(frames[0].rgb, frames[3].rgb);  // the leg moved
  // The camera is fitted once, to the first frame: the sweep does not jump.
  EXPECT_TRUE(matches_baseline("animation_knee_last_frame", result.files[3]));
}

TEST_F(Animation, OggTheoraMovie) {
  render::AnimationOptions animation;
  animation.coordinate = "ankle_angle";
  animation.from = degrees(-30);
  animation.to = degrees(20);
  animation.frames = 6;
  animation.format = "ogv";
  render::RenderOptions options = small_options();
  const fs::path movie = dir_ / "ankle.ogv";
  const render::RenderResult result =
      render::render_animation(render_model(), pose(render_model()), test_bone_model_folder(),
                               options, animation, movie.string());
  ASSERT_EQ(result.files.size(), 1u);
  ASSERT_TRUE(fs::is_regular_file(movie));
  EXPECT_GT(fs::file_size(movie), 1000u);
  std::ifstream in(movie, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "OggS");
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  EXPECT_NE(head.find("\x80theora"), std::string::npos);  // the Theora identification header
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename(), "ankle.ogv") << "left behind: " << entry.path();
  }
}

TEST_F(Animation, OddSizedMovie) {
  render::AnimationOptions animation;
  animation.coordinate = "hip_flexion";
  animation.to = degrees(40);
  animation.frames = 3;
  animation.format = "ogv";
  render::RenderOptions options = small_options();
  options.width = 201;
  options.height = 149;
  const fs::path movie = dir_ / "hip.ogv";
  render::render_animation(render_model(), pose(render_model()), test_bone_model_folder(), options,
                           animation, movie.string());
  EXPECT_GT(fs::file_size(movie), 500u);
}

}  // namespace
}  // namespace reconsim::test
