// render_animation (Render.h): one scene, updated per frame; only matrices and
// muscle points change between frames.
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "model/Evaluation.h"
#include "render/ImageWriter.h"
#include "render/PrivateDisplay.h"
#include "render/Render.h"
#include "render/Scene.h"

namespace reconsim::render {

namespace fs = std::filesystem;

namespace {

void validate_animation(const Model& model, const AnimationOptions& animation) {
  if (model.find_coordinate(animation.coordinate) < 0) {
    throw std::invalid_argument("animation: the model has no coordinate '" + animation.coordinate +
                                "'");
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

std::string frame_name(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", k);
  return name;
}

}  // namespace

RenderResult render_animation(const Model& model, const State& start_pose,
                              const std::string& model_folder, const RenderOptions& options,
                              const AnimationOptions& animation, const std::string& output) {
  validate_options(options, &model);
  validate_animation(model, animation);
  const int coordinate = model.find_coordinate(animation.coordinate);
  State state = evaluated_state(model, start_pose);

  std::error_code error;
  if (animation.format == "png") {
    if (output.empty()) throw std::runtime_error("animation: no output folder named");
    fs::create_directories(output, error);
    if (!fs::is_directory(output, error)) {
      throw std::runtime_error(output + ": error: cannot create the folder for the frames");
    }
    check_writable((fs::path(output) / frame_name(0)).string());
  } else {
    check_writable(output);
  }

  PrivateDisplay display;  // outlives the window (see render_image)
  PrivateDisplay::require_reachable_display();
  RenderResult result;
  ModelScene scene(model, model_folder, options);
  scene.set_antialiasing(true);
  auto set_frame = [&](int k) {
    state.q[coordinate] =
        animation.from + (animation.to - animation.from) * k / (animation.frames - 1);
    evaluate_pose(model, state);
    scene.update(model, state);
  };
  // The camera is fitted once, to the first frame, so the picture does not jump.
  set_frame(0);
  auto window = make_offscreen_window(scene.renderer(), options.width, options.height);
  scene.set_view(parse_view(options.view));

  if (animation.format == "png") {
    for (int k = 0; k < animation.frames; ++k) {
      if (k > 0) set_frame(k);
      const std::string path = (fs::path(output) / frame_name(k)).string();
      write_png(window, path);
      result.files.push_back(path);
    }
  } else {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    const std::string temporary = temporary_path_for(output);
    vtkNew<vtkOggTheoraWriter> movie;
    movie->SetInputConnection(grab->GetOutputPort());
    movie->SetFileName(temporary.c_str());
    movie->SetRate(animation.frames_per_second);
    movie->SetQuality(2);
    window->Render();
    grab->Modified();
    movie->Start();
    for (int k = 0; k < animation.frames && movie->GetError() == 0; ++k) {
      if (k > 0) {
        set_frame(k);
        window->Render();
        grab->Modified();
      }
      movie->Write();
    }
    movie->End();
    const bool failed = movie->GetError() != 0 || !fs::is_regular_file(temporary, error) ||
                        fs::file_size(temporary, error) == 0;
    if (failed) {
      fs::remove(temporary, error);
      throw std::runtime_error(output + ": error: cannot write the movie");
    }
    fs::rename(temporary, output, error);
    if (error) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error(output + ": error: cannot write the movie: " + error.message());
    }
    result.files.push_back(output);
  }
  result.warnings = scene.warnings();
  return result;
}

}  // namespace reconsim::render
