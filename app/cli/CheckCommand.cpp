#include <filesystem>
#include <iostream>

#include "cli/Commands.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/io/JointFileReader.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/MuscleFileReader.h"
#include "reconsim/io/ParseError.h"

namespace reconsim {

namespace {

namespace fs = std::filesystem;

// A muscle file is checked against the joint file it belongs to: the .jnt with the
// same stem beside it, or the only .jnt in its folder.
std::string joint_file_for(const std::string& muscle_file) {
  const fs::path same_stem = fs::path(muscle_file).replace_extension(".jnt");
  if (fs::is_regular_file(same_stem)) return same_stem.string();
  const fs::path folder = fs::path(muscle_file).parent_path();
  return find_joint_file(folder.empty() ? "." : folder.string());
}

std::string check_one(const std::string& file) {
  const std::string extension = fs::path(file).extension().string();
  if (extension == ".msl") {
    JointFileResult joints = read_joint_file(joint_file_for(file));
    read_muscle_file(file, joints.dialect, joints.model);
    return std::to_string(joints.model.muscles.size()) + " muscles";
  }
  if (extension == ".jnt" || fs::is_directory(file)) {
    const LoadedModel loaded = load_model(file);
    for (const std::string& warning : loaded.warnings) std::cerr << warning << "\n";
    return std::to_string(loaded.model.segments.size()) + " segments, " +
           std::to_string(loaded.model.coordinates.size()) + " coordinates, " +
           std::to_string(loaded.model.joints.size()) + " joints, " +
           std::to_string(loaded.model.muscles.size()) + " muscles";
  }
  const BoneMesh mesh = read_bone_file(file);
  return std::to_string(mesh.vertices.size()) + " vertices, " +
         std::to_string(mesh.polygons.size()) + " polygons";
}

}  // namespace

void add_check_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "check",
      "Parse and validate SIMM files: joint (.jnt, read with its muscle file), muscle "
      "(.msl, read with its joint file) and bone files");
  auto files = std::make_shared<std::vector<std::string>>();
  command->add_option("FILE", *files, "files to check")->required();
  command->callback([=, &status] {
    int failures = 0;
    for (const std::string& file : *files) {
      try {
        std::cout << file << ": ok (" << check_one(file) << ")\n";
      } catch (const std::exception& error) {
        print_error(error);
        ++failures;
      }
    }
    status = failures == 0 ? 0 : 1;
  });
}

}  // namespace reconsim
