// Pictures of a model for the command line and Lua: off-screen PNG images and
// coordinate-sweep animations. No VTK types here, so callers need no VTK headers.
//
// Every function reads only the coordinate values (State::q) of the pose it is
// given and evaluates the model itself, so a State straight from State(model)
// with a few coordinates set is enough. Coordinates are SI (radians, metres).
//
// Debian's VTK renders only through X: when DISPLAY is unset or empty these
// functions start a private Xvfb for the call (see PrivateDisplay.h) and stop it
// afterwards. A caller making many pictures can hold one PrivateDisplay for its
// whole run instead, which saves the server start (about 0.2 s) per call.
#pragma once

#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim::render {

struct RenderOptions {
  // "fitted" (an oblique view of the whole model), "anterior", "posterior",
  // "lateral", "medial", "superior", "inferior" (the side the camera looks from,
  // for the model's right leg: X anterior, Y superior, Z lateral).
  std::string view = "fitted";
  int width = 800;  // pixels, 16..8192
  int height = 600;
  // "group" (a fixed color per muscle group, by the muscle's first group),
  // "force" (tendon force / max force), "activation", "fiber_length" (normalized
  // fiber length: short fibers blue, optimal white, long red; a slack muscle gray).
  // A muscle cut by a tenotomy is near-black in every mode.
  std::string color_by = "group";
  // Muscle names drawn highlighted (thicker, yellow); "NAME:k" highlights the
  // muscle's k-th path point (1-based, in file order) instead.
  std::vector<std::string> highlight;
  bool wireframe = false;  // bones as wireframes instead of shaded surfaces
  bool show_bones = true;
  bool show_points = true;       // path points as small spheres (inactive via points hidden)
  bool show_frames = false;      // each segment's frame as RGB = XYZ axes
  bool show_joint_axes = false;  // each joint's rotation axes at the child's origin
  bool show_floor = true;        // a grid under the lowest bone
  // Wrap surfaces, semi-transparent in their shapes (an inactive one as a gray
  // wireframe; one the model marks invisible, WrapObject::visible, not at all).
  bool show_wraps = true;
  // Segments (names) whose wrap surfaces are not drawn, whatever show_wraps says.
  std::vector<std::string> hide_wraps;
  // Folders searched for bone files first, before RECONSIM_GEOMETRY_PATH
  // (colon-separated) and the model's own folders.
  std::vector<std::string> geometry_path;
};

// The accepted values, in the order above (for --help texts and error messages).
const std::vector<std::string>& view_names();
const std::vector<std::string>& color_mode_names();

// Throws std::invalid_argument with a message a user understands for an unknown
// view or color mode or a size out of 16..8192; with a model also for a highlight
// naming an unknown muscle or a point the muscle does not have, and for hide_wraps
// naming an unknown segment.
void validate_options(const RenderOptions& options, const Model* model = nullptr);

struct RenderResult {
  std::vector<std::string> files;     // written, in order
  std::vector<std::string> warnings;  // "file:line: warning: ..." or "warning: ..." (missing bones)
};

// Renders the model at the pose into a PNG of options.width x options.height.
// `model_folder` is the folder of the model's joint file: bone files are searched
// from there. The image is written to a temporary file beside png_path and then
// renamed over it, so a failure never leaves a half-written image. Throws
// std::invalid_argument for bad options, std::runtime_error when the image cannot
// be written or no display can be had. Missing or unreadable bones only warn.
RenderResult render_image(const Model& model, const State& pose, const std::string& model_folder,
                          const RenderOptions& options, const std::string& png_path);

struct AnimationOptions {
  std::string coordinate;  // name, e.g. "knee_angle"
  double from = 0.0;       // SI (radians or metres); a clamped coordinate stays in its range
  double to = 0.0;
  int frames = 30;             // >= 2; frame k is at from + (to - from) * k / (frames - 1)
  std::string format = "png";  // "png": numbered frames; "ogv": an Ogg Theora movie
  int frames_per_second = 25;  // of the movie
};

// Renders a sweep of one coordinate, the other coordinates as in start_pose.
// format "png": `output` is a folder (created if missing) that receives
// frame_0000.png, frame_0001.png, ...; "ogv": `output` is the movie file (written
// to a temporary file, then renamed). Throws like render_image, and
// std::invalid_argument for an unknown coordinate, fewer than 2 frames or an
// unknown format.
RenderResult render_animation(const Model& model, const State& start_pose,
                              const std::string& model_folder, const RenderOptions& options,
                              const AnimationOptions& animation, const std::string& output);

}  // namespace reconsim::render
