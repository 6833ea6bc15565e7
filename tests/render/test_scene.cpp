// The scene: a pose change moves actors and muscle points only; inactive via points
// are hidden; options are checked.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>

#include "reconsim/model/Evaluation.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/render/ColorModes.h"
#include "reconsim/render/ImageWriter.h"
#include "render/RenderTestSupport.h"
#include "reconsim/render/Scene.h"

namespace reconsim::test {
namespace {

using render::ModelScene;

TEST(RenderOptions, UnknownNamesAndSizesAreRejectedClearly) {
  render::RenderOptions options;
  EXPECT_NO_THROW(render::validate_options(options, &render_model()));
  options.view = "sideways";
  try {
    render::validate_options(options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("unknown view 'sideways'"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("lateral"), std::string::npos);
  }
  options = {};
  options.color_by = "mood";
  EXPECT_THROW(render::validate_options(options), std::invalid_argument);
  options = {};
  options.width = 15;
  EXPECT_THROW(render::validate_options(options), std::invalid_argument);
  options = {};
  options.height = 8193;
  EXPECT_THROW(render::validate_options(options), std::invalid_argument);
  options = {};
  options.highlight = {"SOL", "NOSUCH"};
  try {
    render::validate_options(options, &render_model());
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("unknown muscle 'NOSUCH'"), std::string::npos);
  }
  EXPECT_EQ(render::view_names().size(), 7u);
  EXPECT_EQ(render::color_mode_names().size(), 4u);
}

TEST(RenderOptions, HighlightedPointMustExist) {
  render::RenderOptions options = small_options();
  options.highlight = {"SOL:99"};
  EXPECT_THROW(render::validate_options(options, &render_model()), std::invalid_argument);
  EXPECT_THROW(ModelScene(render_model(), test_bone_model_folder(), options),
               std::invalid_argument);
  options.highlight = {"SOL:x"};
  EXPECT_THROW(render::validate_options(options, &render_model()), std::invalid_argument);
  // Checked again against an edited model at the next update.
  options.highlight = {"RF:3"};
  ModelScene scene(render_model(), test_bone_model_folder(), options);
  Model edited = render_model();
  edited.muscles[edited.find_muscle("RF")].points.resize(2);
  const State state = render::evaluated_state(edited, pose(edited));
  EXPECT_THROW(scene.update(edited, state), std::invalid_argument);
}

TEST(ColorModes, ScalesAndSlackMuscles) {
  EXPECT_EQ(render::cool_warm(-1.0), render::cool_warm(0.0));
  EXPECT_EQ(render::cool_warm(2.0), render::cool_warm(1.0));
  EXPECT_GT(render::cool_warm(0.0).b, render::cool_warm(0.0).r);
  EXPECT_GT(render::cool_warm(1.0).r, render::cool_warm(1.0).b);
  EXPECT_FALSE(render::group_color(0) == render::group_color(1));
  State state = render::evaluated_state(render_model(), pose(render_model()));
  const int sol = render_model().find_muscle("SOL");
  state.muscles[sol].slack = true;
  EXPECT_EQ(render::muscle_color(render::ColorMode::FiberLength, render_model(), state, sol),
            render::kSlackColor);
  Model cut = render_model();
  cut.muscles[sol].tenotomized = true;
  for (auto mode : {render::ColorMode::Group, render::ColorMode::Force,
                    render::ColorMode::Activation, render::ColorMode::FiberLength}) {
    EXPECT_EQ(render::muscle_color(mode, cut, state, sol), render::kCutColor);
  }
}

class SceneUpdate : public ::testing::Test {
 protected:
  const Model& model = render_model();
  render::RenderOptions options = small_options();
};

TEST_F(SceneUpdate, APoseChangeMovesActorsAndPointsOnly) {
  ModelScene scene(model, test_bone_model_folder(), options);
  EXPECT_TRUE(scene.warnings().empty());
  EXPECT_EQ(scene.loaded_bone_count(), 9);
  State state = render::evaluated_state(model, pose(model));
  scene.update(model, state);
  auto window = render::make_offscreen_window(scene.renderer(), 160, 120);
  scene.set_view(render::View::Lateral);
  window->Render();

  // Every bone's surface and every muscle's vtkPoints, and their modification times.
  struct Seen {
    vtkDataObject* data;
    vtkMTimeType time;
  };
  std::vector<Seen> bones;
  vtkActorCollection* actors = scene.renderer()->GetActors();
  actors->InitTraversal();
  const int sol = model.find_muscle("SOL");
  vtkActor* sol_actor = scene.muscle_actor(sol);
  vtkPoints* sol_points =
      vtkPolyData::SafeDownCast(sol_actor->GetMapper()->GetInput())->GetPoints();
  const vtkMTimeType sol_points_time = sol_points->GetMTime();
  double sol_before[3];
  sol_points->GetPoint(sol_points->GetNumberOfPoints() - 1, sol_before);
  while (vtkActor* actor = actors->GetNextActor()) {
    vtkDataObject* input = actor->GetMapper()->GetInputDataObject(0, 0);
    if (actor->GetUserMatrix() && input) bones.push_back({input, input->GetMTime()});
  }
  ASSERT_EQ(bones.size(), 9u);
  double femur_bounds_before[6];
  vtkActor* any_bone = nullptr;
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor()) {
    if (actor->GetUserMatrix()) any_bone = actor;  // the last: the toes
  }
  any_bone->GetBounds(femur_bounds_before);

  state.q[model.find_coordinate("knee_angle")] = degrees(-60);
  state.q[model.find_coordinate("ankle_angle")] = degrees(20);
  evaluate_pose(model, state);
  scene.update(model, state);
  window->Render();

  for (const Seen& bone : bones) EXPECT_EQ(bone.data->GetMTime(), bone.time);  // no re-upload
  EXPECT_EQ(vtkPolyData::SafeDownCast(sol_actor->GetMapper()->GetInput())->GetPoints(),
            sol_points);  // the same points, updated in place
  EXPECT_GT(sol_points->GetMTime(), sol_points_time);
  double sol_after[3];
  sol_points->GetPoint(sol_points->GetNumberOfPoints() - 1, sol_after);
  EXPECT_GT(std::abs(sol_after[0] - sol_before[0]) + std::abs(sol_after[1] - sol_before[1]), 0.01);
  double bounds_after[6];
  any_bone->GetBounds(bounds_after);
  EXPECT_GT(std::abs(bounds_after[2] - femur_bounds_before[2]), 0.01);  // the toes moved
}

TEST_F(SceneUpdate, InactiveViaPointsLeaveThePath) {
  // RF wraps over the distal femur only in deep knee flexion (below -83.65 degrees).
  const int rf = model.find_muscle("RF");
  int via = -1;
  for (std::size_t k = 0; k < model.muscles[rf].points.size(); ++k) {
    if (!model.muscles[rf].points[k].ranges.empty()) via = static_cast<int>(k);
  }
  ASSERT_GE(via, 0);
  ModelScene scene(model, test_bone_model_folder(), options);
  auto lines_of = [&](double knee) {
    const State state =
        render::evaluated_state(model, pose(model, {{"knee_angle", degrees(knee)}}));
    scene.update(model, state);
    vtkPolyData* path = vtkPolyData::SafeDownCast(scene.muscle_actor(rf)->GetMapper()->GetInput());
    vtkNew<vtkIdList> ids;
    path->GetLines()->InitTraversal();
    path->GetLines()->GetNextCell(ids);
    std::vector<vtkIdType> result;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) result.push_back(ids->GetId(i));
    return result;
  };
  const std::vector<vtkIdType> extended = lines_of(0);
  const std::vector<vtkIdType> flexed = lines_of(-90);
  EXPECT_EQ(std::count(extended.begin(), extended.end(), via), 0);
  EXPECT_EQ(std::count(flexed.begin(), flexed.end(), via), 1);
  EXPECT_EQ(flexed.size(), extended.size() + 1);
}

TEST_F(SceneUpdate, OptionsChangeWithoutRebuilding) {
  ModelScene scene(model, test_bone_model_folder(), options);
  const State state = render::evaluated_state(model, pose(model));
  scene.update(model, state);
  const int sol = model.find_muscle("SOL");
  double normal[3];
  scene.muscle_actor(sol)->GetProperty()->GetColor(normal);
  const float width = scene.muscle_actor(sol)->GetProperty()->GetLineWidth();
  options.highlight = {"SOL"};
  scene.set_options(options);
  scene.update(model, state);
  double highlighted[3];
  scene.muscle_actor(sol)->GetProperty()->GetColor(highlighted);
  EXPECT_DOUBLE_EQ(highlighted[0], render::kHighlightColor.r);
  EXPECT_DOUBLE_EQ(highlighted[2], render::kHighlightColor.b);
  EXPECT_GT(scene.muscle_actor(sol)->GetProperty()->GetLineWidth(), width);
  EXPECT_FALSE(normal[0] == highlighted[0] && normal[2] == highlighted[2]);
}

// The path points' glyph input: every muscle's points, in model order, with a
// "mask" array (0: not drawn).
vtkPolyData* path_points_of(ModelScene& scene) {
  vtkActorCollection* actors = scene.renderer()->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor()) {
    if (actor->GetMapper() && actor->GetMapper()->IsA("vtkGlyph3DMapper")) {
      return vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
    }
  }
  return nullptr;
}

TEST_F(SceneUpdate, InactiveAndHiddenMusclesPointsAreNotDrawn) {
  ModelScene scene(model, test_bone_model_folder(), options);
  const State state = render::evaluated_state(model, pose(model));
  scene.update(model, state);
  vtkPolyData* points = path_points_of(scene);
  ASSERT_NE(points, nullptr);
  vtkDataArray* mask = points->GetPointData()->GetArray("mask");
  ASSERT_NE(mask, nullptr);
  // First point of each muscle in the glyph set, and which points are active.
  std::vector<int> first(model.muscles.size() + 1, 0);
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    first[m + 1] = first[m] + static_cast<int>(model.muscles[m].points.size());
  }
  ASSERT_EQ(points->GetNumberOfPoints(), first.back());
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    for (std::size_t k = 0; k < model.muscles[m].points.size(); ++k) {
      EXPECT_EQ(mask->GetTuple1(first[m] + k) != 0,
                is_point_active(model.muscles[m].points[k], state))
          << model.muscles[m].name << " point " << k + 1;
    }
  }
  const int sol = model.find_muscle("SOL");
  scene.muscle_actor(sol)->SetVisibility(false);
  scene.update(model, state);
  for (int id = first[sol]; id < first[sol + 1]; ++id) EXPECT_EQ(mask->GetTuple1(id), 0.0);
  EXPECT_NE(mask->GetTuple1(first[sol + 1]), 0.0);  // the next muscle's origin still shows
}

TEST_F(SceneUpdate, AnEditedModelWithAnExtraPathPointIsDrawn) {
  ModelScene scene(model, test_bone_model_folder(), options);
  Model edited = model;
  const int sol = edited.find_muscle("SOL");
  PathPoint extra = edited.muscles[sol].points.back();
  extra.position.x() += 0.02;
  edited.muscles[sol].points.push_back(extra);
  const State state = render::evaluated_state(edited, pose(edited));
  scene.update(edited, state);
  vtkPolyData* path = vtkPolyData::SafeDownCast(scene.muscle_actor(sol)->GetMapper()->GetInput());
  EXPECT_EQ(path->GetNumberOfPoints(), static_cast<vtkIdType>(edited.muscles[sol].points.size()));
}

}  // namespace
}  // namespace reconsim::test
