// render_animation (Render.h): a sweep of one coordinate, drawn as a sequence of
// poses by render_pose_sequence (PoseSequence.h: one scene, updated per frame; only
// matrices and muscle points change between frames).
#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/model/NameSuggestion.h"
#include "reconsim/render/PoseSequence.h"
#include "reconsim/render/Render.h"
#include "reconsim/render/Scene.h"

namespace reconsim::render {

namespace {

void validate_animation(const Model& model, const AnimationOptions& animation) {
  if (model.find_coordinate(animation.coordinate) < 0) {
    throw std::invalid_argument(
        "animation: " +
        unknown_name_message(model, ModelNameKind::Coordinate, animation.coordinate));
  }
  if (animation.frames < 2 || animation.frames > 100000) {
    throw std::invalid_argument("animation: " + std::to_string(animation.frames) +
                                " frames; expected 2 to 100000");
  }
  if (animation.format != "png" && animation.format != "ogv") {
    throw std::invalid_argument("animation: unknown format '" + animation.format +
                                "' (expected png or ogv)");
  }
  if (animation.frames_per_second < 1 || animation.frames_per_second > 240) {
    throw std::invalid_argument("animation: " + std::to_string(animation.frames_per_second) +
                                " frames per second; expected 1 to 240");
  }
}

}  // namespace

RenderResult render_animation(const Model& model, const State& start_pose,
                              const std::string& model_folder, const RenderOptions& options,
                              const AnimationOptions& animation, const std::string& output) {
  validate_options(options, &model);
  validate_animation(model, animation);
  // A sweep is a sequence of poses: the start pose with the coordinate stepped from
  // `from` to `to`.
  const int coordinate = model.find_coordinate(animation.coordinate);
  const State start = evaluated_state(model, start_pose);
  std::vector<PoseValues> poses(static_cast<std::size_t>(animation.frames), start.q);
  for (int k = 0; k < animation.frames; ++k) {
    poses[k][coordinate] =
        animation.from + (animation.to - animation.from) * k / (animation.frames - 1);
  }
  PoseSequenceOptions sequence;
  sequence.format = animation.format;
  sequence.frames_per_second = animation.frames_per_second;
  return render_pose_sequence(model, poses, model_folder, options, sequence, output);
}

}  // namespace reconsim::render
