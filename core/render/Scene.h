// The VTK scene of a model: bones placed by the segment transforms, muscle paths
// (along the arcs of the wraps they touch) colored by a chosen mode, path points,
// wrap surfaces, frames, joint axes and a floor grid.
//
// Geometry is read and uploaded once, at construction; update() for a new pose
// changes only actor matrices, the muscle paths' point coordinates (in place, in
// their vtkPoints) and colors, so a slider drag or an animation frame is cheap. A
// wrap object's mesh is made again only when its shape, sizes or activity change.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/render/CameraPresets.h"
#include "reconsim/render/ColorModes.h"
#include "reconsim/render/Render.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace reconsim::render {

// A State made for the model with the pose's coordinate values, evaluated by
// evaluate_pose(). Throws std::invalid_argument when the pose has a different
// number of coordinates.
State evaluated_state(const Model& model, const State& pose);

class ModelScene {
 public:
  // Reads every segment's bones along the geometry search path (GeometrySearch.h)
  // from `model_folder`. A bone that is missing or cannot be read becomes a
  // warning (warnings()), and its segment is drawn without it. Throws
  // std::invalid_argument for bad options (validate_options).
  ModelScene(const Model& model, const std::string& model_folder, const RenderOptions& options);
  ~ModelScene();
  ModelScene(const ModelScene&) = delete;
  ModelScene& operator=(const ModelScene&) = delete;

  // The display options (all but the geometry path, which only the constructor
  // reads); they take effect at the next update().
  void set_options(const RenderOptions& options);
  const RenderOptions& options() const;

  // Places everything for a state evaluated by evaluate_pose() (muscle colors read
  // its forces and fiber lengths). The model must be the one the scene was made
  // for, or an edited copy of it (moved or added path points, new parameters).
  void update(const Model& model, const State& state);

  // Points the camera (a preset) at the bones and muscles, fitted to the window;
  // call after update() and once the renderer is in a window of its final size.
  void set_view(View view);

  // Smooths edges with FXAA, one extra screen pass: off by default (it halves the
  // frame rate of llvmpipe at 1280x720), on for the images of Render.h.
  void set_antialiasing(bool on);

  vtkRenderer* renderer() const;
  const std::vector<std::string>& warnings() const;
  int loaded_bone_count() const;
  // Bones, muscle paths and the wraps shown, in the root frame as placed by the last
  // update() (xmin, xmax, ymin, ymax, zmin, zmax); the floor is left out.
  void model_bounds(double bounds[6]) const;
  // The actor of a muscle's path (for tests and picking); nullptr when out of range.
  // Hiding it (SetVisibility(false)) hides the muscle's path points too from the
  // next update(), and survives a rebuild for an edited model.
  vtkActor* muscle_actor(int muscle) const;
  // The actor of a wrap object's surface (Model::wrap_objects order; for tests);
  // nullptr when out of range. Its visibility follows the options at each update().
  vtkActor* wrap_actor(int object) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reconsim::render
