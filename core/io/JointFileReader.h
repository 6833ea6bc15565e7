// Reader of SIMM joint files (.jnt) in both dialects (see SimmDialect.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reconsim/io/Preprocessor.h"
#include "reconsim/io/SimmDialect.h"
#include "reconsim/model/Model.h"

namespace reconsim {

struct ReadOptions {
  std::optional<Dialect> dialect;          // nullopt: detect from the file
  std::vector<std::string> include_paths;  // for #include, after the file's own folder
};

struct JointFileResult {
  Model model;  // segments, coordinates, joints and functions (no muscles yet)
  Dialect dialect = Dialect::Simm;
  std::string muscle_file;  // as named by `muscle_file`, if the file names one
  SourceLocation muscle_file_where;  // where it is named
  std::vector<std::string> warnings;
};

// Reads and validates a joint file. Throws ParseError (file:line:col) on the first
// problem: an unknown keyword, a bad number, an undefined segment, coordinate or
// function, a duplicate name, a bad spline, a zero-length axis, ...
JointFileResult read_joint_file(const std::string& path, const ReadOptions& options = {});
JointFileResult parse_joint_tokens(std::vector<Token> tokens, const std::string& file_name,
                                   const ReadOptions& options = {});

// The dialect revealed by a token list (see SimmDialect.h), if any marker is present.
std::optional<Dialect> detect_dialect(const std::vector<Token>& tokens);

// How a kinematic function's knots are scaled from SI to the later dialect's units:
// x by the coordinate it is a function of (degrees for a rotational one) and y by
// what it drives (degrees for a rotation). Functions that no joint uses stay SI.
struct FunctionUnits {
  double x_scale = 1.0;  // SI -> file units
  double y_scale = 1.0;
};
std::vector<FunctionUnits> later_dialect_function_units(const Model& model);

}  // namespace reconsim
