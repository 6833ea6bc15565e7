#include "reconsim/render/GeometrySearch.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <utility>

namespace reconsim::render {

namespace fs = std::filesystem;

const std::vector<std::string>& geometry_extensions() {
  static const std::vector<std::string> extensions{".asc", ".vtp", ".stl", ".obj", ".ply"};
  return extensions;
}

std::vector<std::string> geometry_search_path(const std::string& model_folder,
                                              const std::string& bone_path,
                                              const std::vector<std::string>& explicit_folders) {
  std::vector<std::string> folders;
  auto add = [&folders](const std::string& folder) {
    if (folder.empty()) return;
    for (const std::string& f : folders) {
      if (f == folder) return;
    }
    folders.push_back(folder);
  };
  for (const std::string& folder : explicit_folders) add(folder);
  if (const char* env = std::getenv("RECONSIM_GEOMETRY_PATH")) {
    std::stringstream list(env);
    std::string folder;
    while (std::getline(list, folder, ':')) add(folder);
  }
  const fs::path base = model_folder.empty() ? fs::path(".") : fs::path(model_folder);
  if (!bone_path.empty())
    add(fs::path(bone_path).is_absolute() ? bone_path : (base / bone_path).string());
  add(base.string());
  add((base / "bones").string());
  return folders;
}

std::string opensim_geometry_name(const std::string& bone_file) {
  static const std::pair<const char*, const char*> names[] = {
      {"sacrum", "sacrum.vtp"}, {"r_pelvis", "pelvis.vtp"}, {"r_femur", "r_femur.vtp"},
      {"r_tibia", "tibia.vtp"}, {"r_fibula", "fibula.vtp"}, {"r_pat", "pat.vtp"},
      {"r_talus", "talus.vtp"}, {"r_foot", "foot.vtp"},     {"r_bofoot", "bofoot.vtp"},
  };
  const std::string stem = fs::path(bone_file).stem().string();
  for (const auto& [simm, opensim] : names) {
    if (stem == simm) return opensim;
  }
  return {};
}

std::string find_geometry_file(const std::vector<std::string>& folders,
                               const std::string& bone_file) {
  if (bone_file.empty()) return {};
  std::error_code error;
  auto exists = [&error](const fs::path& p) { return fs::is_regular_file(p, error); };
  auto with_extensions = [&](const fs::path& p) -> std::string {
    if (exists(p)) return p.string();
    for (const std::string& extension : geometry_extensions()) {
      fs::path candidate = p;
      candidate += extension;
      if (exists(candidate)) return candidate.string();
    }
    return {};
  };
  const fs::path written(bone_file);
  if (written.is_absolute()) {
    if (std::string found = with_extensions(written); !found.empty()) return found;
  }
  const fs::path last = written.filename();
  const std::string alias = opensim_geometry_name(bone_file);
  for (const std::string& folder : folders) {
    const fs::path base(folder);
    if (!written.is_absolute()) {
      if (std::string found = with_extensions(base / written); !found.empty()) return found;
    }
    if (last != written) {
      if (std::string found = with_extensions(base / last); !found.empty()) return found;
    }
    if (!alias.empty() && exists(base / alias)) return (base / alias).string();
  }
  return {};
}

}  // namespace reconsim::render
