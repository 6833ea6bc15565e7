#include <iostream>

#include "cli/Commands.h"
#include "cli/ModelArguments.h"
#include "cli/ModelJson.h"
#include "cli/RenamedOptions.h"

namespace reconsim {

void add_info_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "info",
      "Describe a model: segments, coordinates, joints, functions, muscles, wrap objects, groups");
  auto model = std::make_shared<ModelOptions>();
  auto json = std::make_shared<bool>(false);
  ModelOptionsHelp help;
  help.pose.clear();  // a description of the model, at no pose
  add_model_options(command, *model, help);
  // --muscles names muscles in sweep and motion; here it was the muscle file.
  add_removed_option(command, "--muscles", "info's muscle file is now --muscle-file");
  command->add_flag("--json", *json, "print JSON instead of text");
  command->callback([=, &status] {
    try {
      const LoadedModel loaded = load_model(*model);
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
