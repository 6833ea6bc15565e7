// Image regression tests of OpenSim models that wrap: arm26 with its cylinders and
// ellipsoids, and Rajagopal 2016's right knee flexed 100 degrees with the vasti over
// the femur's knee extensor cylinder. Both read ../shared/data and skip without it.
// The wrapped paths come from muscle_path_polyline(), so these baselines follow the
// wrapping code: regenerate them (baselines/README.md) when it changes.
#include <gtest/gtest.h>
#include <vtkActor.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>
#include <algorithm>

#include "reconsim/io/ModelReader.h"
#include "reconsim/render/CameraPresets.h"
#include "reconsim/render/ImageWriter.h"
#include "reconsim/render/PrivateDisplay.h"
#include "reconsim/render/Scene.h"
#include "render/RenderTestSupport.h"

namespace reconsim::test {
namespace {

namespace fs = std::filesystem;

// An OpenSim model of ../shared/data with every wrap surface drawn (the files mark
// most of them hidden for OpenSim's own viewer, a display choice these images do
// not follow), or nullopt when the data is absent.
std::optional<Model> shared_model(const std::string& file) {
  const std::string path = shared_data_dir() + "/opensim-models/" + file;
  if (!fs::is_regular_file(path)) return std::nullopt;
  Model model = load_model(path).model;
  for (WrapObject& w : model.wrap_objects) w.visible = true;
  return model;
}

void set_coordinate(const Model& model, State& state, const std::string& name, double value) {
  const int c = model.find_coordinate(name);
  ASSERT_GE(c, 0) << name;
  state.q[c] = value;
}

render::RenderOptions wrap_image_options() {
  render::RenderOptions options = small_options();
  options.geometry_path = {shared_data_dir() + "/opensim-geometry"};
  return options;
}

// Draws as render_image does (FXAA, the options' size), the camera along `view`
// fitted to `bounds`, or to the whole model when bounds is null; only the muscles
// in `muscles` when it is not empty (as the viewer hides a group).
std::string draw(const std::string& name, const Model& model, const State& pose,
                 const render::RenderOptions& options, render::View view,
                 const double* bounds = nullptr, const std::vector<int>& muscles = {}) {
  const std::string path = render_output_dir() + "/" + name + ".actual.png";
  const State state = render::evaluated_state(model, pose);
  render::ModelScene scene(model, "", options);
  scene.set_antialiasing(true);
  if (!muscles.empty()) {
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
      scene.muscle_actor(m)->SetVisibility(
          std::find(muscles.begin(), muscles.end(), m) != muscles.end());
    }
  }
  scene.update(model, state);
  auto window = render::make_offscreen_window(scene.renderer(), options.width, options.height);
  scene.set_view(view);
  if (bounds) render::apply_view(scene.renderer(), view, bounds);
  render::write_png(window, path);
  return path;
}

TEST(WrapImages, Arm26WithItsWraps) {
  const std::optional<Model> model = shared_model("arm26.osim");
  if (!model) GTEST_SKIP() << "arm26.osim not found under " << shared_data_dir();
  ASSERT_EQ(model->wrap_objects.size(), 4u);
  State pose(*model);
  set_coordinate(*model, pose, "r_shoulder_elev", 30.0 * M_PI / 180.0);
  set_coordinate(*model, pose, "r_elbow_flex", 100.0 * M_PI / 180.0);
  render::RenderOptions options = wrap_image_options();
  options.view = "lateral";
  const std::string image = draw("arm26_wraps", *model, pose, options, render::View::Lateral);
  EXPECT_TRUE(matches_baseline("arm26_wraps", image));
}

TEST(WrapImages, RajagopalRightKneeAt100DegreesWithTheVastiWrapped) {
  std::optional<Model> model = shared_model("Rajagopal2016.osim");
  if (!model) GTEST_SKIP() << "Rajagopal2016.osim not found under " << shared_data_dir();
  // The three vasti and the one cylinder they wrap over (the knee's other seven
  // cylinders and sixty muscles would hide them).
  const int knee_extensors = model->find_wrap_object("KnExt_at_fem_r");
  ASSERT_GE(knee_extensors, 0);
  std::vector<int> vasti;
  for (const char* name : {"vasint_r", "vaslat_r", "vasmed_r"}) {
    const int m = model->find_muscle(name);
    ASSERT_GE(m, 0) << name;
    ASSERT_EQ(model->muscles[m].wraps.size(), 1u) << name;
    EXPECT_EQ(model->muscles[m].wraps[0].object, knee_extensors) << name;
    vasti.push_back(m);
  }
  for (int k = 0; k < static_cast<int>(model->wrap_objects.size()); ++k) {
    model->wrap_objects[k].visible = k == knee_extensors;
  }
  State pose(*model);
  set_coordinate(*model, pose, "knee_angle_r", 100.0 * M_PI / 180.0);
  render::RenderOptions options = wrap_image_options();
  options.view = "lateral";
  // The lines, the surface and the bone are what is compared: no points or markers.
  options.show_points = false;
  // The camera on the right knee: a box round the tibia's origin (the knee).
  const State state = render::evaluated_state(*model, pose);
  const int tibia = model->find_segment("tibia_r");
  ASSERT_GE(tibia, 0);
  const Eigen::Vector3d knee = state.segment_to_root[tibia].translation;
  const double bounds[6] = {knee.x() - 0.12, knee.x() + 0.12, knee.y() - 0.12,
                            knee.y() + 0.16, knee.z() - 0.06, knee.z() + 0.06};
  const std::string image = draw("rajagopal_knee_wraps", *model, pose, options,
                                 render::View::Lateral, bounds, vasti);
  EXPECT_TRUE(matches_baseline("rajagopal_knee_wraps", image));
}

}  // namespace
}  // namespace reconsim::test
