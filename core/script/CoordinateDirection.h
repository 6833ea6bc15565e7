// Which way a coordinate's sign runs, in words a user knows: the error of a range
// given backwards says it, so that "from = 10, to = -120" for a knee flexion can be
// fixed without reading the model files.
#pragma once

#include <string>

#include "reconsim/model/Model.h"

namespace reconsim {

// "knee_angle runs from -120 deg (flexion: knee_bend) to 10 deg (extension:
// knee_ext)": the coordinate's range in user units (degrees or metres), each end
// with the movement toward it and the muscle groups that act that way.
std::string coordinate_direction(const Model& model, int coordinate);

// Throws std::invalid_argument, prefixed by `what` ("Model:sweep"), unless
// from < to (SI values of the coordinate): an empty or backward range says which
// way the coordinate runs.
void require_increasing_range(const Model& model, int coordinate, double from, double to,
                              const std::string& what);

}  // namespace reconsim
