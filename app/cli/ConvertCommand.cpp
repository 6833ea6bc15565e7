#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli/Commands.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/OsimWriter.h"

namespace reconsim {

namespace {

// What `convert` and `import` do with the model they read: its warnings to stderr, then
// the later dialect's joint and muscle files in `out_dir`, named `base_name` or after the
// file read.
void write_as_simm(const LoadedModel& loaded, const std::string& out_dir,
                   const std::string& base_name, bool overwrite) {
  for (const std::string& warning : loaded.warnings) std::cerr << warning << "\n";
  const std::string base =
      base_name.empty() ? std::filesystem::path(loaded.joint_file).stem().string() : base_name;
  const SavedFiles saved = save_model(loaded.model, out_dir, base, overwrite);
  std::cout << "wrote " << saved.joint_file << " and " << saved.muscle_file << "\n";
}

// `reconsim import model.osim --out DIR`: an OpenSim model as SIMM files (the
// warnings say what was read but not kept).
void add_import_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "import", "Read an OpenSim model (.osim) and write it as SIMM joint and muscle files");
  auto file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto base_name = std::make_shared<std::string>();
  auto overwrite = std::make_shared<bool>(false);
  command->add_option("MODEL.osim", *file, "the OpenSim model")->required();
  command->add_option("--out", *out_dir, "the folder to write into")->required();
  command->add_option("--name", *base_name, "the name of the written files (default: the input's)");
  command->add_flag("--force", *overwrite, "replace files that exist already");
  command->callback([=, &status] {
    try {
      if (std::filesystem::path(*file).extension() != ".osim") {
        throw std::runtime_error(*file +
                                 ": not an OpenSim model (.osim); `convert` reads SIMM files");
      }
      write_as_simm(load_model(*file), *out_dir, *base_name, *overwrite);
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

// `reconsim export MODEL --osim out.osim`: any model as OpenSim 4 (OsimWriter.h).
void add_export_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand("export", "Write a model as an OpenSim 4 model (.osim)");
  auto model = std::make_shared<std::string>();
  auto muscle_file = std::make_shared<std::string>();
  auto osim = std::make_shared<std::string>();
  auto overwrite = std::make_shared<bool>(false);
  command->add_option("MODEL", *model, "the joint file, a model folder or an .osim file")
      ->required();
  command->add_option("IN.msl", *muscle_file, "the muscle file, if not beside the joint file");
  command->add_option("--osim", *osim, "the .osim file to write")->required();
  command->add_flag("--force", *overwrite, "replace the file if it exists");
  command->callback([=, &status] {
    try {
      const LoadedModel loaded = load_model(*model, *muscle_file);
      for (const std::string& warning : loaded.warnings) std::cerr << warning << "\n";
      export_osim(loaded.model, *osim, *overwrite);
      std::cout << "wrote " << *osim << "\n";
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

}  // namespace

void add_convert_command(CLI::App& app, int& status) {
  add_import_command(app, status);
  add_export_command(app, status);
  auto* command = app.add_subcommand(
      "convert", "Read a model in either SIMM dialect and write it in the later dialect");
  auto joint_file = std::make_shared<std::string>();
  auto muscle_file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto base_name = std::make_shared<std::string>();
  auto overwrite = std::make_shared<bool>(false);
  command->add_option("IN.jnt", *joint_file, "the joint file (or a model folder)")->required();
  command->add_option("IN.msl", *muscle_file, "the muscle file, if not beside the joint file");
  command->add_option("--out", *out_dir, "the folder to write into")->required();
  command->add_option("--name", *base_name, "the name of the written files (default: the input's)");
  command->add_flag("--force", *overwrite, "replace files that exist already");
  command->callback([=, &status] {
    try {
      write_as_simm(load_model(*joint_file, *muscle_file), *out_dir, *base_name, *overwrite);
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

}  // namespace reconsim
