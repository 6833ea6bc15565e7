// Image regression tests: each renders the shipped model (with the tests' simple
// bones, so that baselines do not follow the surrogate bone generator) and
// compares it with baselines/<name>.png.
#include <gtest/gtest.h>

#include <filesystem>

#include "reconsim/render/Render.h"
#include "render/RenderTestSupport.h"

namespace reconsim::test {
namespace {

namespace fs = std::filesystem;

std::string render_to(const std::string& name, const render::RenderOptions& options,
                      const State& state) {
  const std::string path = render_output_dir() + "/" + name + ".actual.png";
  const render::RenderResult result =
      render::render_image(render_model(), state, test_bone_model_folder(), options, path);
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
  return path;
}

// A pose that shows every joint bent a little, so views tell left from right.
State bent_pose() {
  return pose(
      render_model(),
      {{"hip_flexion", degrees(20)}, {"knee_angle", degrees(-35)}, {"ankle_angle", degrees(-10)}});
}

class CameraPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(CameraPreset, MatchesBaseline) {
  render::RenderOptions options = small_options();
  options.view = GetParam();
  const std::string name = "view_" + GetParam();
  const std::string image = render_to(name, options, bent_pose());
  const Image png = read_png(image);
  EXPECT_EQ(png.width, 320);
  EXPECT_EQ(png.height, 240);
  EXPECT_TRUE(matches_baseline(name, image));
}

INSTANTIATE_TEST_SUITE_P(Views, CameraPreset,
                         ::testing::Values("fitted", "anterior", "posterior", "lateral", "medial",
                                           "superior", "inferior"),
                         [](const auto& info) { return info.param; });

class ColorMode : public ::testing::TestWithParam<std::string> {};

TEST_P(ColorMode, MatchesBaseline) {
  render::RenderOptions options = small_options();
  options.view = "lateral";
  options.color_by = GetParam();
  const std::string name = "color_" + GetParam();
  EXPECT_TRUE(matches_baseline(name, render_to(name, options, bent_pose())));
}

INSTANTIATE_TEST_SUITE_P(Modes, ColorMode,
                         ::testing::Values("group", "force", "activation", "fiber_length"),
                         [](const auto& info) { return info.param; });

TEST(ImageRegression, Wireframe) {
  render::RenderOptions options = small_options();
  options.wireframe = true;
  EXPECT_TRUE(matches_baseline("wireframe", render_to("wireframe", options, bent_pose())));
}

TEST(ImageRegression, HighlightedMusclesAndPoint) {
  render::RenderOptions options = small_options();
  options.view = "posterior";
  options.highlight = {"TIBPOST", "SOL", "SEMITEN:2"};
  EXPECT_TRUE(matches_baseline("highlight", render_to("highlight", options, bent_pose())));
}

TEST(ImageRegression, FramesJointAxesNoPointsNoFloor) {
  render::RenderOptions options = small_options();
  options.show_frames = true;
  options.show_joint_axes = true;
  options.show_points = false;
  options.show_floor = false;
  EXPECT_TRUE(matches_baseline("frames_axes", render_to("frames_axes", options, bent_pose())));
}

TEST(ImageRegression, OpenSimBonesOnTheDefaultModel) {
  const std::string geometry = shared_data_dir() + "/opensim-geometry";
  if (!fs::is_regular_file(geometry + "/tibia.vtp")) {
    GTEST_SKIP() << "OpenSim geometry not found at " << geometry;
  }
  render::RenderOptions options = small_options();
  options.geometry_path = {geometry};
  options.view = "fitted";
  const std::string path = render_output_dir() + "/opensim_bones.actual.png";
  const render::RenderResult result =
      render::render_image(render_model(), bent_pose(), shipped_model_dir(), options, path);
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
  EXPECT_TRUE(matches_baseline("opensim_bones", path));
}

// The shipped model as a user sees it: its own surrogate bones (made by
// core/geometry's generator), from the shipped folder. Its baseline follows the
// generator: regenerate it deliberately when the surrogates change.
TEST(ImageRegression, SurrogateBonesOfTheShippedModel) {
  if (!fs::is_directory(shipped_model_dir() + "/bones")) {
    GTEST_SKIP() << "the shipped model has no bones/ folder yet";
  }
  for (const char* view : {"lateral", "anterior"}) {
    render::RenderOptions options = small_options();
    options.view = view;
    const std::string name = std::string("surrogate_bones_") + view;
    const std::string path = render_output_dir() + "/" + name + ".actual.png";
    const render::RenderResult result =
        render::render_image(render_model(), bent_pose(), shipped_model_dir(), options, path);
    EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
    EXPECT_TRUE(matches_baseline(name, path));
  }
}

}  // namespace
}  // namespace reconsim::test
