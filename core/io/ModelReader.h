// Loading a whole SIMM model: a joint file and its muscle file.
#pragma once

#include <string>
#include <vector>

#include "reconsim/io/JointFileReader.h"
#include "reconsim/model/Model.h"

namespace reconsim {

struct LoadedModel {
  Model model;
  Dialect dialect = Dialect::Simm;
  std::string joint_file;
  std::string muscle_file;  // empty when the model has no muscle file
  std::vector<std::string> warnings;  // "file:line: warning: ..." or "warning: ..."
};

// `path` is a .jnt file, a folder holding exactly one .jnt file, or an OpenSim model
// (.osim, io/OsimReader.h; coordinates and muscles keep their OpenSim names). The muscle file
// is `muscle_path` when given, else the one the joint file names (`muscle_file`),
// else the .msl beside the joint file with the same stem, if there is one.
// Throws ParseError for any problem in the files.
LoadedModel load_model(const std::string& path, const std::string& muscle_path = "",
                       const ReadOptions& options = {});

// The joint file a folder holds (ParseError when there is none or more than one).
std::string find_joint_file(const std::string& folder);

// Where a segment's bone file is: the name as written, relative to the joint file's
// folder and the model's bone_path, tried as is and with the usual extensions.
// Empty when it is not found.
std::string find_bone_file(const std::string& model_folder, const std::string& bone_path,
                           const std::string& bone_file);

}  // namespace reconsim
