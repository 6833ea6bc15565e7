// Where a segment's bone surfaces are: the folders searched, in order, and the
// names tried in each (no VTK here).
//
// The search path is the caller's folders (--geometry-path), then the folders of
// RECONSIM_GEOMETRY_PATH (colon-separated), then the model's own: its bone_path,
// its folder, and its bones/ folder. The caller's folders come first so that an
// OpenSim geometry folder shows the real bones instead of the shipped surrogates.
#pragma once

#include <string>
#include <vector>

namespace reconsim::render {

// The extensions tried after a name as written: SIMM ASCII (.asc; NORM_ASCII too)
// and the VTK readers' formats.
const std::vector<std::string>& geometry_extensions();

std::vector<std::string> geometry_search_path(const std::string& model_folder,
                                              const std::string& bone_path,
                                              const std::vector<std::string>& explicit_folders);

// The file OpenSim's geometry folders use for a bone of the 1990 model ("r_tibia"
// -> "tibia.vtp"; not tibia_r.vtp, which is mirrored); empty when it has none.
// Takes the name as written, with or without folders and extension.
std::string opensim_geometry_name(const std::string& bone_file);

// The first file found for a bone (the name as written in the joint file, e.g.
// "bones/r_femur"): in each folder in order, the name as written, then its last
// component, each as is and with every extension, then its OpenSim name. An
// absolute name is tried as is first. Empty when none exists.
std::string find_geometry_file(const std::vector<std::string>& folders,
                               const std::string& bone_file);

}  // namespace reconsim::render
