// `reconsim motion`: a quantity of the muscles along a recorded motion (section 7.3: the
// muscle-tendon lengths of a walk), as CSV, an OpenSim storage and a plot over time.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/Commands.h"
#include "cli/ModelArguments.h"
#include "cli/MotionArguments.h"
#include "cli/RenamedOptions.h"
#include "reconsim/io/AtomicFile.h"
#ifdef RECONSIM_HAVE_RENDER
#include "reconsim/render/PlotFiles.h"
#endif

namespace reconsim {

namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

bool is_motion_file(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".mot" || ext == ".sto";
}

}  // namespace

void add_motion_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "motion",
      "A quantity of the muscles along a recorded motion (.mot/.sto): CSV, .sto and a plot");
  struct Options {
    ModelOptions model;
    std::string motion_path, quantity = "muscle_tendon_length", muscles = "all";
    std::string mapping, moment_coordinate, csv, sto, size;
    int width = 800, height = 600;
    std::vector<std::string> plots;
    bool print_mapping = false;
  };
  auto o = std::make_shared<Options>();
  ModelOptionsHelp help;
  help.model = "a .jnt file or a model folder (with only a motion given: the shipped model)";
  help.pose = "the coordinates the motion does not drive, e.g. subtalar_angle=5";
  add_model_options(command, o->model, help);
  command->add_option("MOTION", o->motion_path, "the motion, an OpenSim .mot or .sto file");
  command->add_option(
      "--quantity", o->quantity,
      "one of: " + joined(motion_quantity_names()) + " (default muscle_tendon_length)");
  command->add_option("--muscles", o->muscles, "muscle names, comma-separated, or all (default)");
  command->add_option("--moment-coordinate", o->moment_coordinate,
                      "the coordinate of moment arms and moments");
  add_renamed_option(command, "--moment-coord", "--moment-coordinate", o->moment_coordinate);
  command->add_option("--mapping", o->mapping,
                      "a coordinate mapping file (default: by name, or the built-in OpenSim "
                      "gait mapping when the model has none of the motion's names)");
  command->add_flag("--print-mapping", o->print_mapping,
                    "print the built-in OpenSim gait -> 1990 lower limb mapping, to edit");
  command->add_option("--csv", o->csv, "write the curves as CSV (time, then one column each)");
  command->add_option("--sto", o->sto, "write the curves as an OpenSim storage (.sto)");
  command->add_option("--plot", o->plots, "draw the curves over time: .png, .svg or .pdf")
      ->take_all();
  command->add_option("--width", o->width, "plot width in pixels (default 800)");
  command->add_option("--height", o->height, "plot height in pixels (default 600)");
  add_renamed_option(command, "--size", "--width and --height", o->size);
  command->callback([o, &status] {
    try {
      if (o->print_mapping) {
        std::cout << opensim_gait_to_lower_limb_1990_text();
        status = 0;
        return;
      }
      // `reconsim motion walk.mot`: the shipped model.
      if (o->motion_path.empty() && is_motion_file(o->model.model_path)) {
        o->motion_path = o->model.model_path;
        o->model.model_path.clear();
      }
      if (o->motion_path.empty()) throw std::invalid_argument("motion: name the motion file");
      const std::optional<MotionQuantity> quantity = parse_motion_quantity(o->quantity);
      if (!quantity) {
        throw std::invalid_argument(unknown_motion_quantity_message(o->quantity));
      }
      // Check the plot options before the work, so that a typo costs nothing.
#ifdef RECONSIM_HAVE_RENDER
      std::vector<render::PlotFileOptions> plots;
      for (const std::string& path : o->plots) {
        render::PlotFileOptions file;
        file.path = path;
        file.width = o->width;
        file.height = o->height;
        if (!o->size.empty()) parse_size(o->size, file.width, file.height);
        render::validate_plot_file_options(file);
        plots.push_back(file);
      }
#else
      const std::vector<std::string>& plots = o->plots;
      if (!plots.empty()) {
        throw std::invalid_argument("--plot needs the render layer, which this build lacks");
      }
#endif

      const LoadedModel loaded = load_model(o->model);
      const Model& model = loaded.model;
      const Motion motion = read_motion(o->motion_path);
      const CoordinateMapping mapping = choose_mapping(model, motion, o->mapping);
      const ResolvedMapping resolved = resolve_mapping(mapping, model, motion);
      for (const std::string& w : mapping_warnings(resolved, o->motion_path)) {
        std::cerr << w << "\n";
      }
      const State pose = posed_state(model, o->model);
      const bool about_a_coordinate =
          quantity->kind == MotionQuantity::Kind::Engine &&
          (quantity->engine == Quantity::MomentArm || quantity->engine == Quantity::Moment ||
           quantity->engine == Quantity::ActiveMoment);
      if (about_a_coordinate && o->moment_coordinate.empty()) {
        throw std::invalid_argument(o->quantity +
                                    " needs the coordinate it is about: --moment-coordinate NAME");
      }
      MotionSeriesSpec spec;
      spec.quantity = *quantity;
      spec.muscles = split_muscle_names(o->muscles);
      spec.moment_coordinate = o->moment_coordinate;
      const MotionSeries series = compute_motion_series(model, pose, motion, resolved, spec);
      for (const std::string& w :
           clamping_warnings(series.coordinates, series.clamped_frames, series.time.size())) {
        std::cerr << w << "\n";
      }

      if (o->csv.empty() && o->sto.empty() && plots.empty()) {
        std::cout << motion_series_csv(series);
        status = 0;
        return;
      }
      if (!o->csv.empty()) {
        write_file_atomically(o->csv, motion_series_csv(series));
        std::cout << "wrote " << o->csv << "\n";
      }
      if (!o->sto.empty()) {
        write_sto(motion_series_to_motion(series), o->sto);
        std::cout << "wrote " << o->sto << "\n";
      }
#ifdef RECONSIM_HAVE_RENDER
      if (!plots.empty()) {
        render::write_plots(motion_plot_data(series, o->motion_path), plots);
        for (const auto& file : plots) std::cout << "wrote " << file.path << "\n";
      }
#endif
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

}  // namespace reconsim
