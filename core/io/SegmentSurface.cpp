#include "reconsim/io/SegmentSurface.h"

#include <filesystem>
#include <stdexcept>

#include "reconsim/io/BoneFile.h"

namespace reconsim {

namespace fs = std::filesystem;

std::vector<std::string> bone_folders(const std::string& model_folder,
                                      const std::string& bone_path) {
  std::vector<std::string> folders;
  auto add = [&folders](const std::string& folder) {
    for (const std::string& f : folders) {
      if (f == folder) return;
    }
    folders.push_back(folder);
  };
  const fs::path base = model_folder.empty() ? fs::path(".") : fs::path(model_folder);
  if (!bone_path.empty()) {
    add(fs::path(bone_path).is_absolute() ? bone_path : (base / bone_path).string());
  }
  add(base.string());
  add((base / "bones").string());
  return folders;
}

std::string find_simm_bone_file(const std::vector<std::string>& folders,
                                const std::string& bone_file) {
  if (bone_file.empty()) return {};
  std::error_code error;
  auto found = [&error](fs::path p) -> std::string {
    if (fs::is_regular_file(p, error)) return p.string();
    p += ".asc";
    if (fs::is_regular_file(p, error)) return p.string();
    return {};
  };
  const fs::path written(bone_file);
  if (written.is_absolute()) {
    if (std::string path = found(written); !path.empty()) return path;
  }
  for (const std::string& folder : folders) {
    if (!written.is_absolute()) {
      if (std::string path = found(fs::path(folder) / written); !path.empty()) return path;
    }
    if (written.filename() != written) {
      if (std::string path = found(fs::path(folder) / written.filename()); !path.empty()) {
        return path;
      }
    }
  }
  return {};
}

std::vector<BoneMesh> read_segment_bones(const Model& model, int segment,
                                         const std::vector<std::string>& folders) {
  if (segment < 0 || segment >= static_cast<int>(model.segments.size())) {
    throw std::invalid_argument("no segment " + std::to_string(segment + 1) + " (the model has " +
                                std::to_string(model.segments.size()) + ")");
  }
  const Segment& s = model.segments[segment];
  std::vector<BoneMesh> meshes;
  for (std::size_t b = 0; b < s.bone_files.size(); ++b) {
    const std::string& bone = s.bone_files[b];
    // An osteotomy's fragments are in the model until it is saved.
    if (const auto made = model.made_bones.find(bone); made != model.made_bones.end()) {
      meshes.push_back(*made->second);
      scale_bone_mesh(meshes.back(), s.bone_scale(b));
      continue;
    }
    const std::string path = find_simm_bone_file(folders, bone);
    if (path.empty()) {
      std::string searched;
      for (const std::string& f : folders) searched += (searched.empty() ? "" : ", ") + f;
      throw std::runtime_error("bone file " + bone + " of segment " + s.name +
                               " was not found (looked in " + searched + ")");
    }
    meshes.push_back(read_bone_file(path));
    scale_bone_mesh(meshes.back(), s.bone_scale(b));
  }
  return meshes;
}

}  // namespace reconsim
