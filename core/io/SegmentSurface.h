// The bone surfaces of a segment as SIMM bone files (Delp 1990, Appendix C), read
// for geometry questions that need no rendering: where on the bone a path point
// should sit (the muscle editor's "attach to bone", section 3.3).
//
// A segment names its bones as the joint file writes them ("bones/r_femur"),
// relative to the model's folder or its bone_path. core/render finds the same
// files for drawing (GeometrySearch.h), and also VTK formats; here only SIMM's
// ASCII formats (Ascii1990 and NORM_ASCII) are read, as the model ships them.
#pragma once

#include <string>
#include <vector>

#include "reconsim/model/BoneMesh.h"
#include "reconsim/model/Model.h"

namespace reconsim {

// The folders a model's bone files are looked for in, in order: its bone_path
// (relative to the model's folder unless absolute), the model's folder, and its
// bones/ folder.
std::vector<std::string> bone_folders(const std::string& model_folder,
                                      const std::string& bone_path);

// The first file found for a bone (the name as written): in each folder, the name
// as written and then its last component, each as is and with ".asc". An absolute
// name is tried as is first. Empty when none exists.
std::string find_simm_bone_file(const std::vector<std::string>& folders,
                                const std::string& bone_file);

// The meshes of `segment`'s bones (index into model.segments), in its order, a made
// bone (Model::made_bones) taken from the model, each scaled by its Segment::bone_scales; empty
// when the segment has none. Throws std::invalid_argument for a bad segment index,
// std::runtime_error naming the file and the folders when a bone file is not found, and ParseError
// when one cannot be read.
std::vector<BoneMesh> read_segment_bones(const Model& model, int segment,
                                         const std::vector<std::string>& folders);

}  // namespace reconsim
