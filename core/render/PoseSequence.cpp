// render_pose_sequence (PoseSequence.h): one scene, updated per frame (only matrices and
// muscle points change between frames); render_animation's sweeps come here too.
#include "reconsim/render/PoseSequence.h"

#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "reconsim/io/AtomicFile.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/render/CameraPresets.h"
#include "reconsim/render/ImageWriter.h"
#include "reconsim/render/PrivateDisplay.h"
#include "reconsim/render/Scene.h"

namespace reconsim::render {

namespace fs = std::filesystem;

namespace {

void validate_sequence(const Model& model, const std::vector<PoseValues>& poses,
                       const PoseSequenceOptions& sequence) {
  if (poses.empty()) throw std::invalid_argument("pose sequence: no poses to render");
  if (poses.size() > 100000) {
    throw std::invalid_argument("pose sequence: " + std::to_string(poses.size()) +
                                " poses; expected at most 100000");
  }
  for (const PoseValues& pose : poses) {
    if (pose.size() != model.coordinates.size()) {
      throw std::invalid_argument("pose sequence: a pose was made for another model");
    }
  }
  if (sequence.format != "png" && sequence.format != "ogv") {
    throw std::invalid_argument("pose sequence: unknown format '" + sequence.format +
                                "' (expected png or ogv)");
  }
  if (sequence.frames_per_second < 1 || sequence.frames_per_second > 240) {
    throw std::invalid_argument("pose sequence: " + std::to_string(sequence.frames_per_second) +
                                " frames per second; expected 1 to 240");
  }
}

std::string frame_name(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04zu.png", k);
  return name;
}

}  // namespace

RenderResult render_pose_sequence(const Model& model, const std::vector<PoseValues>& poses,
                                  const std::string& model_folder, const RenderOptions& options,
                                  const PoseSequenceOptions& sequence, const std::string& output) {
  validate_options(options, &model);
  validate_sequence(model, poses, sequence);

  std::error_code error;
  if (sequence.format == "png") {
    if (output.empty()) throw std::runtime_error("pose sequence: no output folder named");
    fs::create_directories(output, error);
    if (!fs::is_directory(output, error)) {
      throw std::runtime_error(output + ": cannot create the folder for the frames");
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
  // One evaluated state reused for every frame: only q changes between poses.
  State state(model);
  auto set_frame = [&](std::size_t k) {
    state.q = poses[k];
    evaluate_pose(model, state);
    scene.update(model, state);
  };
  set_frame(0);
  auto window = make_offscreen_window(scene.renderer(), options.width, options.height);
  scene.set_view(parse_view(options.view));

  if (sequence.format == "png") {
    for (std::size_t k = 0; k < poses.size(); ++k) {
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
    write_file_atomically_with(output, [&](const std::string& temporary) {
      vtkNew<vtkOggTheoraWriter> movie;
      movie->SetInputConnection(grab->GetOutputPort());
      movie->SetFileName(temporary.c_str());
      movie->SetRate(sequence.frames_per_second);
      movie->SetQuality(2);
      window->Render();
      grab->Modified();
      movie->Start();
      for (std::size_t k = 0; k < poses.size() && movie->GetError() == 0; ++k) {
        if (k > 0) {
          set_frame(k);
          window->Render();
          grab->Modified();
        }
        movie->Write();
      }
      movie->End();
      std::error_code ignored;
      if (movie->GetError() != 0 || fs::file_size(temporary, ignored) == 0 || ignored) {
        throw std::runtime_error("cannot write the movie " + output);
      }
    });
    result.files.push_back(output);
  }
  result.warnings = scene.warnings();
  return result;
}

}  // namespace reconsim::render
