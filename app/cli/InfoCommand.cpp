#include <iostream>

#include "cli/Commands.h"
#include "cli/ModelJson.h"
#include "cli/RenamedOptions.h"
#include "common/ResourcePaths.h"
#include "reconsim/io/ModelReader.h"

namespace reconsim {

void add_info_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "info", "Describe a model: segments, coordinates, joints, functions, muscles, groups");
  auto model = std::make_shared<std::string>();
  auto muscles = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  command->add_option("MODEL", *model,
                      "a .jnt file (its .msl beside it) or a model folder; "
                      "default: the shipped 1990 lower-limb model");
  command->add_option("--muscle-file", *muscles, "the muscle file, if not beside the joint file");
  // --muscles names muscles in sweep and motion; here it was the muscle file.
  add_removed_option(command, "--muscles", "info's muscle file is now --muscle-file");
  command->add_flag("--json", *json, "print JSON instead of text");
  command->callback([=, &status] {
    try {
      const LoadedModel loaded =
          load_model(model->empty() ? default_model_path() : *model, *muscles);
      for (const std::string& warning : loaded.warnings) std::cerr << warning << "\n";
      if (*json) {
        std::cout << model_to_json(loaded).dump(2) << "\n";
      } else {
        print_model_summary(loaded, std::cout);
      }
      status = 0;
    } catch (const std::exception& error) {
      print_error(error);
      status = 1;
    }
  });
}

}  // namespace reconsim
