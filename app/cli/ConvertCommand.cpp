#include <filesystem>
#include <iostream>

#include "cli/Commands.h"
#include "io/ModelReader.h"
#include "io/ModelWriter.h"

namespace reconsim {

void add_convert_command(CLI::App& app, int& status) {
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
      const LoadedModel loaded = load_model(*joint_file, *muscle_file);
      for (const std::string& warning : loaded.warnings) std::cerr << warning << "\n";
      const std::string base = base_name->empty()
                                   ? std::filesystem::path(loaded.joint_file).stem().string()
                                   : *base_name;
      const SavedFiles saved = save_model(loaded.model, *out_dir, base, *overwrite);
      std::cout << "wrote " << saved.joint_file << " and " << saved.muscle_file << "\n";
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

}  // namespace reconsim
