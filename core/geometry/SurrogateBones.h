// Surrogate bone surfaces for the Delp 1990 lower limb: smooth, closed meshes built from the
// model itself (joint centres, muscle attachment points, segment frames) and hand-chosen
// anatomical proportions (geometry/BoneRecipes.h), for a model shipped without the real bone
// files. They are written as SIMM NORM_ASCII bone files, one per bone name of the model.
#pragma once

#include <string>
#include <vector>

#include "reconsim/geometry/Polygonize.h"
#include "reconsim/model/BoneMesh.h"
#include "reconsim/model/Model.h"

namespace reconsim {

struct SurrogateBoneSpec {
  std::string name;     // the bone file's name without folder and extension: "r_femur"
  std::string segment;  // the segment whose frame it is in: "femur"
  SurfaceOptions surface;
};

struct SurrogateBone {
  std::string name;
  std::string segment;
  BoneMesh mesh;
};

// The 9 bones, in the order of the model's joint file: sacrum, r_pelvis, r_femur, r_tibia,
// r_fibula, r_pat, r_talus, r_foot, r_bofoot.
const std::vector<SurrogateBoneSpec>& surrogate_bone_specs();

// Builds every surrogate bone. Deterministic: the same model gives the same meshes, bit for bit.
// Throws std::invalid_argument naming what is missing when the model lacks a segment, joint
// or muscle point the shapes are placed from; std::runtime_error if a surface fails its checks.
std::vector<SurrogateBone> make_surrogate_bones(const Model& model);

// Writes each bone to folder/<name>.asc (NORM_ASCII, with normals), creating the folder if
// needed. Without `overwrite`, refuses (std::runtime_error listing them) when any of the files
// exists, before writing anything. Each file is written to a temporary file and renamed, so a
// failure never leaves a truncated bone file. Returns the paths written.
std::vector<std::string> write_surrogate_bones(const std::vector<SurrogateBone>& bones,
                                               const std::string& folder, bool overwrite);

}  // namespace reconsim
