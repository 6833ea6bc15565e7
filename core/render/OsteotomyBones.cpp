#include "reconsim/render/OsteotomyBones.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ParseError.h"
#include "reconsim/render/BoneCut.h"
#include "reconsim/render/BoneGeometry.h"
#include "reconsim/render/GeometrySearch.h"

namespace reconsim::render {

namespace {

bool is_vtk_format(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".vtp" || extension == ".stl" || extension == ".obj" || extension == ".ply";
}

// The mesh as the file holds it: SIMM files exactly as written (the viewer's
// surfaces have normals and split creases, which would open the surface).
BoneMesh read_bone(const std::string& path) {
  if (!is_vtk_format(path)) return read_bone_file(path);
  return from_poly_data(read_geometry(path));
}

}  // namespace

std::optional<SegmentBoneCut> cut_segment_bones(const Model& model, int segment,
                                                const Eigen::Vector3d& point,
                                                const Eigen::Vector3d& normal) {
  const std::vector<std::string> folders = geometry_search_path(model.folder, model.bone_path, {});
  std::vector<BoneMesh> meshes;
  const Segment& cut_segment = model.segments.at(segment);
  for (std::size_t b = 0; b < cut_segment.bone_files.size(); ++b) {
    const std::string& bone = cut_segment.bone_files[b];
    // The fragments are cut from the bones as drawn, scaled: they need no scale of their own.
    if (const auto made = model.made_bones.find(bone); made != model.made_bones.end()) {
      meshes.push_back(*made->second);
      scale_bone_mesh(meshes.back(), cut_segment.bone_scale(b));
      continue;
    }
    const std::string path = find_geometry_file(folders, bone);
    if (path.empty()) return std::nullopt;
    try {
      meshes.push_back(read_bone(path));
      scale_bone_mesh(meshes.back(), cut_segment.bone_scale(b));
    } catch (const ParseError& error) {
      // The reader's place and message, without its "error:" label: the printer adds one.
      throw std::invalid_argument("cannot cut bone " + bone + ": " + error.where().to_string() +
                                  ": " + error.message());
    }
  }
  SegmentFragments cut;
  try {
    cut = cut_bones(meshes, point, normal);
  } catch (const std::exception& error) {
    throw std::invalid_argument("cannot cut the bones of segment " + model.segments[segment].name +
                                ": " + error.what() +
                                " (bones = false moves the muscles and joints without "
                                "cutting the bones)");
  }
  return SegmentBoneCut{std::move(cut.below), std::move(cut.above)};
}

}  // namespace reconsim::render
