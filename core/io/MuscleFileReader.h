// Reader of SIMM muscle files (.msl) in both dialects (see SimmDialect.h).
#pragma once

#include <string>
#include <vector>

#include "reconsim/io/JointFileReader.h"
#include "reconsim/io/Preprocessor.h"
#include "reconsim/model/Model.h"

namespace reconsim {

// Reads the muscles into `model`, whose segments and coordinates (from the joint
// file) the muscle file refers to. Via-point ranges are read in `dialect`'s units.
// Throws ParseError (file:line:col) on the first problem; `model` is then unchanged.
void read_muscle_file(const std::string& path, Dialect dialect, Model& model,
                      const ReadOptions& options = {});
void parse_muscle_tokens(std::vector<Token> tokens, const std::string& file_name,
                         Dialect dialect, Model& model);

}  // namespace reconsim
