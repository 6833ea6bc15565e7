// What RenderOptions::highlight names: whole muscles ("SOL") or single path
// points ("SOL:2", 1-based), checked against a model (no VTK here).
#pragma once

#include <string>
#include <vector>

#include "reconsim/model/Model.h"

namespace reconsim::render {

struct HighlightEntry {
  int muscle = -1;
  int point = -1;  // 0-based; -1 for the whole muscle
};

// Throws std::invalid_argument naming the entry for an unknown muscle, a point
// number that is not a positive integer, or a point the muscle does not have.
std::vector<HighlightEntry> parse_highlight(const Model& model,
                                            const std::vector<std::string>& names);

}  // namespace reconsim::render
