#include "reconsim/render/Render.h"

#include <stdexcept>

#include "reconsim/model/Evaluation.h"
#include "reconsim/model/NameSuggestion.h"
#include "reconsim/render/Highlight.h"
#include "reconsim/render/ImageWriter.h"
#include "reconsim/render/PrivateDisplay.h"
#include "reconsim/render/Scene.h"

namespace reconsim::render {

const std::vector<std::string>& view_names() {
  static const std::vector<std::string> names{"fitted", "anterior", "posterior", "lateral",
                                              "medial", "superior", "inferior"};
  return names;
}

const std::vector<std::string>& color_mode_names() {
  static const std::vector<std::string> names{"group", "force", "activation", "fiber_length"};
  return names;
}

void validate_options(const RenderOptions& options, const Model* model) {
  parse_view(options.view);
  parse_color_mode(options.color_by);
  auto check_size = [](const char* what, int value) {
    if (value < 16 || value > 8192) {
      throw std::invalid_argument(std::string("image ") + what + " " + std::to_string(value) +
                                  " is out of range (16 to 8192 pixels)");
    }
  };
  check_size("width", options.width);
  check_size("height", options.height);
  if (model) {
    parse_highlight(*model, options.highlight);
    for (const std::string& segment : options.hide_wraps) {
      if (model->find_segment(segment) < 0) {
        throw std::invalid_argument(
            "hide_wraps: " + unknown_name_message(*model, ModelNameKind::Segment, segment));
      }
    }
  }
}

State evaluated_state(const Model& model, const State& pose) {
  State state(model);
  if (pose.q.size() != state.q.size()) {
    throw std::invalid_argument("the pose has " + std::to_string(pose.q.size()) +
                                " coordinate values; the model has " +
                                std::to_string(state.q.size()) + " coordinates");
  }
  state.q = pose.q;
  evaluate_pose(model, state);
  return state;
}

RenderResult render_image(const Model& model, const State& pose, const std::string& model_folder,
                          const RenderOptions& options, const std::string& png_path) {
  validate_options(options, &model);
  check_writable(png_path);  // before the display and the bones: fail fast
  const State state = evaluated_state(model, pose);

  // The display outlives the window: Xlib exits the process when its server
  // goes away under an open connection.
  PrivateDisplay display;
  PrivateDisplay::require_reachable_display();
  RenderResult result;
  {
    ModelScene scene(model, model_folder, options);
    scene.set_antialiasing(true);
    scene.update(model, state);
    auto window = make_offscreen_window(scene.renderer(), options.width, options.height);
    scene.set_view(parse_view(options.view));
    write_png(window, png_path);
    result.warnings = scene.warnings();
  }
  result.files.push_back(png_path);
  return result;
}

}  // namespace reconsim::render
