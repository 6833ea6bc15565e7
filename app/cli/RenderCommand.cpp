// `reconsim render` and `reconsim animate`: pictures of a model without a display
// (the render layer starts a private Xvfb when DISPLAY is unset).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli/Commands.h"
#include "cli/ModelArguments.h"
#include "cli/MotionArguments.h"
#include "cli/RenamedOptions.h"
#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/render/PoseSequence.h"
#include "reconsim/render/Render.h"

namespace reconsim {

namespace {

namespace fs = std::filesystem;

// The options both commands share: the model, the pose and how to draw it.
struct PictureArguments {
  ModelOptions model;
  std::string view = "fitted";
  int width = 800;
  int height = 600;
  std::string size;  // --size WxH, renamed --width and --height
  std::string color_by = "group";
  std::string highlight;
  bool wireframe = false;
  bool show_bones = true;
  bool show_points = true;
  bool show_floor = true;
  bool show_frames = false;
  bool show_joint_axes = false;
  bool show_wraps = true;
  std::string hide_wraps;
  std::vector<std::string> geometry_path;
  std::string out;
};

// "A,B,,C" -> {A, B, C}: the lists of names the options take comma-separated.
std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    if (end > begin) names.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

void add_picture_options(CLI::App* command, PictureArguments& a) {
  add_model_options(command, a.model);
  command->add_option("--view", a.view, "camera: " + joined(render::view_names()));
  // The flags are the Lua keys of rs.render with dashes (docs/glossary.md).
  command->add_option("--width", a.width, "image width in pixels (default 800)");
  command->add_option("--height", a.height, "image height in pixels (default 600)");
  add_renamed_option(command, "--size", "--width and --height", a.size);
  command->add_option("--color-by", a.color_by,
                      "muscle colors: " + joined(render::color_mode_names()));
  command->add_option("--highlight", a.highlight,
                      "muscles to highlight, e.g. TIBPOST,SOL (NAME:k for a muscle's k-th point)");
  command->add_flag("--wireframe", a.wireframe, "bones as wireframes");
  command->add_flag("--show-bones,!--no-show-bones", a.show_bones, "draw the bones (default)");
  command->add_flag("--show-points,!--no-show-points", a.show_points,
                    "draw the path points (default)");
  command->add_flag("--show-floor,!--no-show-floor", a.show_floor, "draw the floor grid (default)");
  command->add_flag("--show-frames", a.show_frames, "show each segment's frame");
  command->add_flag("--show-joint-axes", a.show_joint_axes, "show the joints' rotation axes");
  command->add_flag("--show-wraps,!--no-show-wraps", a.show_wraps,
                    "draw the wrap surfaces (default; inactive ones as gray wireframes)");
  command->add_option("--hide-wraps", a.hide_wraps,
                      "segments whose wrap surfaces are not drawn, e.g. r_humerus,base");
  add_renamed_flag(command, "--no-points", "--no-show-points", a.show_points, false);
  add_renamed_flag(command, "--no-floor", "--no-show-floor", a.show_floor, false);
  add_renamed_flag(command, "--segment-frames", "--show-frames", a.show_frames, true);
  add_renamed_flag(command, "--joint-axes", "--show-joint-axes", a.show_joint_axes, true);
  command
      ->add_option("--geometry-path", a.geometry_path,
                   "folders searched for bone files first (e.g. an OpenSim Geometry folder); "
                   "repeatable")
      ->take_all();
}

render::RenderOptions render_options(const PictureArguments& a) {
  render::RenderOptions options;
  options.view = a.view;
  options.width = a.width;
  options.height = a.height;
  if (!a.size.empty()) parse_size(a.size, options.width, options.height);
  options.color_by = a.color_by;
  options.highlight = split_names(a.highlight);
  options.wireframe = a.wireframe;
  options.show_bones = a.show_bones;
  options.show_points = a.show_points;
  options.show_floor = a.show_floor;
  options.show_frames = a.show_frames;
  options.show_joint_axes = a.show_joint_axes;
  options.show_wraps = a.show_wraps;
  options.hide_wraps = split_names(a.hide_wraps);
  options.geometry_path = a.geometry_path;
  return options;
}

struct PosedModel {
  LoadedModel loaded;
  State state;
  std::string folder;
};

PosedModel load_posed(const PictureArguments& a) {
  PosedModel posed;
  posed.loaded = load_model(a.model);
  posed.state = posed_state(posed.loaded.model, a.model);
  posed.folder = fs::path(posed.loaded.joint_file).parent_path().string();
  return posed;
}

void report(const render::RenderResult& result) {
  for (const std::string& warning : result.warnings) std::cerr << warning << "\n";
  if (result.files.size() == 1) {
    std::cout << "wrote " << result.files.front() << "\n";
  } else if (!result.files.empty()) {
    std::cout << "wrote " << result.files.size() << " files: " << result.files.front() << " ... "
              << result.files.back() << "\n";
  }
}

}  // namespace

void add_render_command(CLI::App& app, int& status) {
  auto* command =
      app.add_subcommand("render", "Draw the model at a pose into a PNG (no display needed)");
  auto a = std::make_shared<PictureArguments>();
  add_picture_options(command, *a);
  command->add_option("--out", a->out, "the PNG file to write")->required();
  command->callback([a, &status] {
    try {
      const render::RenderOptions options = render_options(*a);
      PosedModel posed = load_posed(*a);
      render::validate_options(options, &posed.loaded.model);
      report(render::render_image(posed.loaded.model, posed.state, posed.folder, options, a->out));
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

namespace {

// `animate --motion`: every --every'th frame of the motion, posed through the mapping, the
// coordinates the motion does not drive as --pose sets them.
render::RenderResult animate_motion(const PosedModel& posed, const render::RenderOptions& options,
                                    const std::string& motion_path, const std::string& mapping_path,
                                    int every, int fps, bool fps_given, const std::string& format,
                                    const std::string& out) {
  if (every < 1) throw std::invalid_argument("--every must be 1 or more");
  const Model& model = posed.loaded.model;
  const Motion motion = read_motion(motion_path);
  const ResolvedMapping mapping =
      resolve_mapping(choose_mapping(model, motion, mapping_path), model, motion);
  for (const std::string& w : mapping_warnings(mapping, motion_path)) std::cerr << w << "\n";
  for (const std::string& w :
       clamping_warnings(mapping_coordinate_names(model, mapping),
                         clamped_frame_counts(model, motion, mapping), motion.frame_count())) {
    std::cerr << w << "\n";
  }
  std::vector<render::PoseValues> poses;
  State pose = posed.state;
  for (std::size_t f = 0; f < motion.frame_count(); f += static_cast<std::size_t>(every)) {
    apply_motion_frame(model, motion, mapping, f, pose);
    poses.push_back(pose.q);
  }
  render::PoseSequenceOptions sequence;
  sequence.format = format;
  sequence.frames_per_second = fps;
  // A movie plays in real time unless --fps says otherwise: the motion's frame rate over
  // the frames skipped.
  if (!fps_given && motion.frame_count() > 1) {
    const double step = (motion.time.back() - motion.time.front()) /
                        static_cast<double>(motion.frame_count() - 1) * every;
    sequence.frames_per_second =
        std::max(1, std::min(240, static_cast<int>(std::lround(1.0 / step))));
  }
  return render::render_pose_sequence(model, poses, posed.folder, options, sequence, out);
}

}  // namespace

void add_animate_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "animate",
      "Draw a sweep of one coordinate, or a recorded motion (--motion), as numbered PNG "
      "frames or an Ogg Theora movie");
  auto a = std::make_shared<PictureArguments>();
  auto coordinate = std::make_shared<std::string>();
  auto from = std::make_shared<double>(0.0);
  auto to = std::make_shared<double>(0.0);
  auto frames = std::make_shared<int>(30);
  auto format = std::make_shared<std::string>();
  auto fps = std::make_shared<int>(25);
  auto motion = std::make_shared<std::string>();
  auto mapping = std::make_shared<std::string>();
  auto every = std::make_shared<int>(1);
  add_picture_options(command, *a);
  auto* coord_option =
      command->add_option("--coordinate", *coordinate, "the coordinate to sweep, e.g. knee_angle");
  auto* renamed_coord_option = add_renamed_option(command, "--coord", "--coordinate", *coordinate);
  auto* from_option = command->add_option("--from", *from, "first value (degrees or metres)");
  auto* to_option = command->add_option("--to", *to, "last value (degrees or metres)");
  auto* motion_option = command->add_option(
      "--motion", *motion, "play a recorded motion (.mot/.sto) instead of a sweep");
  motion_option->excludes(coord_option)->excludes(from_option)->excludes(to_option);
  command
      ->add_option("--mapping", *mapping,
                   "with --motion: the coordinate mapping file (default as `reconsim motion`)")
      ->needs(motion_option);
  command->add_option("--every", *every, "with --motion: draw every N-th frame (default 1)")
      ->needs(motion_option);
  command->add_option("--frames", *frames, "number of frames (at least 2; default 30)");
  command->add_option("--format", *format,
                      "png (numbered frames in the --out folder) or ogv (a movie); default: "
                      "ogv when --out ends in .ogv, else png");
  auto* fps_option = command->add_option(
      "--fps", *fps, "frames per second of a movie (default 25; a motion's own rate)");
  command->add_option("--out", a->out, "a folder for PNG frames, or the .ogv file")->required();
  command->callback([=, &status] {
    try {
      reject_both(coord_option, renamed_coord_option);
      if (!motion->empty() && renamed_coord_option->count() > 0) {
        throw std::invalid_argument("--motion plays a recorded motion: it takes no --coordinate");
      }
      const render::RenderOptions options = render_options(*a);
      PosedModel posed = load_posed(*a);
      render::validate_options(options, &posed.loaded.model);
      const std::string chosen_format = !format->empty()                         ? *format
                                        : fs::path(a->out).extension() == ".ogv" ? "ogv"
                                                                                 : "png";
      if (!motion->empty()) {
        report(animate_motion(posed, options, *motion, *mapping, *every, *fps,
                              fps_option->count() > 0, chosen_format, a->out));
        status = 0;
        return;
      }
      if (coordinate->empty() || from_option->count() == 0 || to_option->count() == 0) {
        throw std::invalid_argument("animate: needs --coordinate, --from and --to, or --motion");
      }
      const int c = require_coordinate(posed.loaded.model, *coordinate);
      const Coordinate& coord = posed.loaded.model.coordinates[c];
      render::AnimationOptions animation;
      animation.coordinate = *coordinate;
      animation.from = coordinate_from_user(coord, *from);
      animation.to = coordinate_from_user(coord, *to);
      animation.frames = *frames;
      animation.frames_per_second = *fps;
      animation.format = chosen_format;
      report(render::render_animation(posed.loaded.model, posed.state, posed.folder, options,
                                      animation, a->out));
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

}  // namespace reconsim
