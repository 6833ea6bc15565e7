// The acceptance pixel test: lengthening the soleus's tendon by 2 cm at 10 degrees
// of dorsiflexion drops its force (about 0.82 to 0.07 of its maximum), and under
// color_by "force" its pixels change from warm to cool. The model on disk is not
// touched: the edit is made on a copy.
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reconsim/model/Evaluation.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/render/ColorModes.h"
#include "reconsim/render/ImageWriter.h"
#include "render/RenderTestSupport.h"
#include "reconsim/render/Scene.h"

namespace reconsim::test {
namespace {

namespace fs = std::filesystem;

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

double color_distance(const std::array<int, 3>& pixel, const render::Rgb& c) {
  return std::abs(pixel[0] - 255 * c.r) + std::abs(pixel[1] - 255 * c.g) +
         std::abs(pixel[2] - 255 * c.b);
}

TEST(SoleusForceColor, LengtheningTheTendonChangesTheSoleusPixels) {
  const std::string muscle_file_before = file_text(shipped_muscle_file());
  const Model& original = render_model();
  Model lengthened = original;
  const int sol = original.find_muscle("SOL");
  lengthened.muscles[sol].parameter(MuscleParameter::TendonSlackLength) =
      original.parameter(sol, MuscleParameter::TendonSlackLength) + 0.02;

  render::RenderOptions options = small_options();
  options.width = 400;
  options.height = 300;
  options.view = "posterior";
  options.color_by = "force";
  options.show_bones = false;  // nothing but muscles in front of the soleus
  options.show_points = false;
  const State at_10 = pose(original, {{"ankle_angle", degrees(10)}});

  // Where the soleus is on the screen: the middle of each of its lines, projected
  // with the same scene and camera as render_image uses.
  std::vector<std::array<int, 2>> soleus_pixels;
  render::Rgb before_color, after_color;
  {
    const State state = render::evaluated_state(original, at_10);
    render::ModelScene scene(original, shipped_model_dir(), options);
    scene.update(original, state);
    auto window = render::make_offscreen_window(scene.renderer(), options.width, options.height);
    scene.set_view(render::View::Posterior);
    window->Render();
    const Muscle& m = original.muscles[sol];
    for (std::size_t k = 0; k + 1 < m.points.size(); ++k) {
      const Eigen::Vector3d mid =
          0.5 * (point_in_root(m.points[k], state) + point_in_root(m.points[k + 1], state));
      vtkNew<vtkCoordinate> c;
      c->SetCoordinateSystemToWorld();
      c->SetValue(mid.x(), mid.y(), mid.z());
      const int* display = c->GetComputedDisplayValue(scene.renderer());
      soleus_pixels.push_back({display[0], display[1]});
    }
    before_color = render::muscle_color(render::ColorMode::Force, original, state, sol);
    const State after = render::evaluated_state(lengthened, at_10);
    after_color = render::muscle_color(render::ColorMode::Force, lengthened, after, sol);
  }
  ASSERT_FALSE(soleus_pixels.empty());
  EXPECT_GT(before_color.r, before_color.b);  // warm: high force
  EXPECT_GT(after_color.b, after_color.r);    // cool: little force

  const std::string before_png = render_output_dir() + "/soleus_before.png";
  const std::string after_png = render_output_dir() + "/soleus_after.png";
  render::render_image(original, at_10, shipped_model_dir(), options, before_png);
  render::render_image(lengthened, at_10, shipped_model_dir(), options, after_png);
  const Image before = read_png(before_png);
  const Image after = read_png(after_png);
  ASSERT_EQ(before.width, 400);
  ASSERT_EQ(after.width, 400);

  int changed = 0;
  for (const auto& [x, y] : soleus_pixels) {
    ASSERT_TRUE(x >= 0 && x < before.width && y >= 0 && y < before.height);
    const auto b = before.at(x, y);
    const auto a = after.at(x, y);
    SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
    // Each image shows the soleus there in its own force color (shading aside).
    if (color_distance(b, before_color) < color_distance(b, after_color) &&
        color_distance(a, after_color) < color_distance(a, before_color)) {
      ++changed;
    }
  }
  EXPECT_GE(changed, static_cast<int>(soleus_pixels.size()) - 1)
      << "before " << before_png << ", after " << after_png;
  EXPECT_EQ(file_text(shipped_muscle_file()), muscle_file_before);  // the model's files untouched
}

}  // namespace
}  // namespace reconsim::test
