#include "reconsim/io/ModelReader.h"

#include <algorithm>
#include <filesystem>

#include "reconsim/io/MuscleFileReader.h"
#include "reconsim/io/OsimReader.h"
#include "reconsim/io/ParseError.h"
#include "reconsim/io/Preprocessor.h"

namespace reconsim {

namespace fs = std::filesystem;

std::string find_joint_file(const std::string& folder) {
  std::vector<std::string> found;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (entry.is_regular_file() && entry.path().extension() == ".jnt") {
      found.push_back(entry.path().string());
    }
  }
  if (error) throw ParseError({folder, 0, 0}, "cannot read the folder: " + error.message());
  if (found.empty()) throw ParseError({folder, 0, 0}, "the folder holds no joint file (.jnt)");
  if (found.size() > 1) {
    std::sort(found.begin(), found.end());
    throw ParseError({folder, 0, 0}, "the folder holds several joint files (" + found[0] +
                                         ", " + found[1] + ", ...); name one");
  }
  return found.front();
}

std::string find_bone_file(const std::string& model_folder, const std::string& bone_path,
                           const std::string& bone_file) {
  static const char* const extensions[] = {"", ".asc", ".vtp", ".stl", ".obj", ".ply"};
  std::vector<fs::path> folders{fs::path(model_folder)};
  if (!bone_path.empty()) folders.insert(folders.begin(), fs::path(model_folder) / bone_path);
  for (const fs::path& folder : folders) {
    for (const char* extension : extensions) {
      const fs::path candidate = folder / (bone_file + extension);
      std::error_code error;
      if (fs::is_regular_file(candidate, error)) return candidate.string();
    }
  }
  return {};
}

LoadedModel load_model(const std::string& path, const std::string& muscle_path,
                       const ReadOptions& options) {
  std::error_code error;
  if (!fs::exists(path, error)) throw ParseError({path, 0, 0}, "no such file or folder");
  // OpenSim's models are read by their own reader, into the same model.
  if (fs::path(path).extension() == ".osim" && !fs::is_directory(path, error)) {
    if (!muscle_path.empty()) {
      throw ParseError({path, 0, 0}, "an OpenSim model holds its muscles; no muscle file is read");
    }
    return read_osim(path);
  }
  LoadedModel loaded;
  loaded.joint_file = fs::is_directory(path, error) ? find_joint_file(path) : path;

  JointFileResult joints = read_joint_file(loaded.joint_file, options);
  loaded.model = std::move(joints.model);
  loaded.model.folder =
      fs::absolute(fs::path(loaded.joint_file).parent_path()).lexically_normal().string();
  loaded.dialect = joints.dialect;
  loaded.warnings = std::move(joints.warnings);

  const fs::path folder = fs::path(loaded.joint_file).parent_path();
  if (!muscle_path.empty()) {
    loaded.muscle_file = muscle_path;
  } else if (!joints.muscle_file.empty()) {
    loaded.muscle_file = (folder / joints.muscle_file).string();
  } else {
    const fs::path beside = fs::path(loaded.joint_file).replace_extension(".msl");
    if (fs::is_regular_file(beside, error)) loaded.muscle_file = beside.string();
  }
  if (!loaded.muscle_file.empty()) {
    if (!fs::is_regular_file(loaded.muscle_file, error)) {
      if (muscle_path.empty() && !joints.muscle_file.empty()) {
        throw ParseError(joints.muscle_file_where,
                         "the muscle file '" + joints.muscle_file +
                             "' does not exist (looked for " + loaded.muscle_file + ")");
      }
      throw ParseError({loaded.muscle_file, 0, 0}, "the muscle file does not exist");
    }
    read_muscle_file(loaded.muscle_file, loaded.dialect, loaded.model, options);
  }

  // One line for all missing bones: a model without geometry is still usable.
  std::string missing;
  int missing_count = 0;
  for (const Segment& segment : loaded.model.segments) {
    for (const std::string& bone : segment.bone_files) {
      if (!find_bone_file(folder.string(), loaded.model.bone_path, bone).empty()) continue;
      missing += (missing_count++ == 0 ? "" : ", ") + bone + " (" + segment.name + ")";
    }
  }
  if (missing_count > 0) {
    loaded.warnings.push_back("warning: " + std::to_string(missing_count) +
                              " bone file(s) not found, shown without surfaces: " + missing);
  }
  return loaded;
}

}  // namespace reconsim
