// Comparing two models number by number: for round-trip tests, for checking that
// two transcriptions of one model agree, and for undo tests.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "reconsim/model/Model.h"

namespace reconsim {

struct CompareOptions {
  double relative_tolerance = 0.0;  // 0: numbers must be exactly equal
  double absolute_tolerance = 0.0;  // for numbers near zero
  // Names in the first model that the second calls differently (segments and
  // coordinates; e.g. the 1990 file's "2" for "femur", "q4" for "knee_angle").
  std::map<std::string, std::string> renamed;
  bool compare_bone_files = true;
  // Each segment's markers (names, positions, weights, flags), in order.
  bool compare_markers = true;
  // Model::made_bones: the same bone names, and for each the same mesh (its numbers
  // within the tolerances above).
  bool compare_made_bones = true;
  // A wrap object's default ellipsoid method and its visibility, which OpenSim's
  // files do not hold (its shape, place, sizes, quadrant and activity always count).
  bool compare_wrap_display = true;
};

// Each difference found, as a readable line ("muscle SOL: max_force 2839 vs 2840");
// empty when the models are equal.
std::vector<std::string> compare_models(const Model& a, const Model& b,
                                        const CompareOptions& options = {});

}  // namespace reconsim
