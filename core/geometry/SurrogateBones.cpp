#include "reconsim/geometry/SurrogateBones.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "reconsim/geometry/BoneRecipes.h"
#include "reconsim/geometry/SegmentLandmarks.h"
#include "reconsim/io/BoneFile.h"

namespace reconsim {

namespace fs = std::filesystem;

namespace {

// Grid spacing and size per bone: about a fifth of the thinnest part's radius, and a few
// thousand triangles, which keeps every file near 100-250 kB.
SurfaceOptions surface(double voxel_size, int target_triangles) {
  SurfaceOptions options;
  options.voxel_size = voxel_size;
  options.target_triangles = target_triangles;
  return options;
}

ImplicitShape shape_of(const std::string& name, const SegmentLandmarks& landmarks) {
  if (name == "sacrum") return sacrum_shape(landmarks);
  if (name == "r_pelvis") return hemipelvis_shape(landmarks);
  if (name == "r_femur") return femur_shape(landmarks);
  if (name == "r_tibia") return tibia_shape(landmarks);
  if (name == "r_fibula") return fibula_shape(landmarks);
  if (name == "r_pat") return patella_shape(landmarks);
  if (name == "r_talus") return talus_shape(landmarks);
  if (name == "r_foot") return foot_shape(landmarks);
  if (name == "r_bofoot") return toes_shape(landmarks);
  throw std::invalid_argument("no surrogate shape for bone '" + name + "'");
}

}  // namespace

const std::vector<SurrogateBoneSpec>& surrogate_bone_specs() {
  static const std::vector<SurrogateBoneSpec> specs = {
      {"sacrum", "pelvis", surface(0.0012, 2400)},  {"r_pelvis", "pelvis", surface(0.0012, 4000)},
      {"r_femur", "femur", surface(0.0012, 4000)},  {"r_tibia", "tibia", surface(0.0012, 3500)},
      {"r_fibula", "tibia", surface(0.0008, 2000)}, {"r_pat", "patella", surface(0.0006, 1200)},
      {"r_talus", "talus", surface(0.0006, 1500)},  {"r_foot", "calcn", surface(0.0008, 4500)},
      {"r_bofoot", "toes", surface(0.0006, 2500)},
  };
  return specs;
}

std::vector<SurrogateBone> make_surrogate_bones(const Model& model) {
  // Look up every segment first, so a model lacking one fails before any meshing.
  std::vector<SegmentLandmarks> landmarks;
  for (const SurrogateBoneSpec& spec : surrogate_bone_specs()) {
    landmarks.push_back(segment_landmarks(model, spec.segment));
  }
  std::vector<SurrogateBone> bones;
  for (std::size_t i = 0; i < surrogate_bone_specs().size(); ++i) {
    const SurrogateBoneSpec& spec = surrogate_bone_specs()[i];
    const ImplicitShape shape = shape_of(spec.name, landmarks[i]);
    try {
      bones.push_back(SurrogateBone{spec.name, spec.segment, polygonize(shape, spec.surface)});
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("surrogate bone '" + spec.name + "': " + e.what());
    }
  }
  return bones;
}

std::vector<std::string> write_surrogate_bones(const std::vector<SurrogateBone>& bones,
                                               const std::string& folder, bool overwrite) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) {
    throw std::runtime_error("cannot write the bone files: '" + folder + "' is not a folder");
  }
  fs::create_directories(folder, ec);
  if (ec) {
    throw std::runtime_error("cannot create the folder '" + folder + "': " + ec.message());
  }
  std::vector<std::string> paths;
  std::string existing;
  for (const SurrogateBone& bone : bones) {
    const fs::path path = fs::path(folder) / (bone.name + ".asc");
    paths.push_back(path.string());
    if (fs::exists(path, ec)) existing += (existing.empty() ? "" : ", ") + path.string();
  }
  if (!overwrite && !existing.empty()) {
    throw std::runtime_error("refusing to overwrite existing bone files (use --force): " +
                             existing);
  }
  for (std::size_t i = 0; i < bones.size(); ++i) {
    write_bone_file(bones[i].mesh, BoneFileFormat::NormAscii, paths[i]);
  }
  return paths;
}

}  // namespace reconsim
