// A rendered sequence of arbitrary poses (a recorded motion played through a model, section
// 7.3), where render_animation (Render.h) sweeps one coordinate. No VTK types here.
#pragma once

#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/render/Render.h"

namespace reconsim::render {

struct PoseSequenceOptions {
  std::string format = "png";  // "png": numbered frames in a folder; "ogv": an Ogg Theora movie
  int frames_per_second = 25;  // of the movie, 1..240
};

// A pose: the model's coordinate values (State::q), SI units.
using PoseValues = std::vector<double>;

// Renders one frame per pose, the camera fitted to the first pose so that the picture
// does not jump. The outputs are those of
// render_animation: frame_0000.png, ... in the `output` folder (created if missing), or the
// movie written to a temporary file and renamed. Throws like render_animation, and
// std::invalid_argument for no poses, a pose made for another model, or an unknown format.
RenderResult render_pose_sequence(const Model& model, const std::vector<PoseValues>& poses,
                                  const std::string& model_folder, const RenderOptions& options,
                                  const PoseSequenceOptions& sequence, const std::string& output);

}  // namespace reconsim::render
