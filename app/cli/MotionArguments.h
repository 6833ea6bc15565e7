// What `reconsim motion` and `reconsim animate --motion` share: the mapping file or the
// default mapping, the names of the coordinates driven and the --muscles list. (Their
// rules, shared with rs.motion and the motion player, are in core: the default mapping and
// the warnings in io/CoordinateMapping.h, the plot over time in plot/MotionPlot.h.)
#pragma once

#include <string>
#include <vector>

#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/model/Model.h"
#include "reconsim/plot/MotionPlot.h"
#include "reconsim/plot/MotionSeries.h"

namespace reconsim {

// The mapping read from `mapping_path`, or with none named the default mapping of every
// player (default_coordinate_mapping, io/CoordinateMapping.h).
CoordinateMapping choose_mapping(const Model& model, const Motion& motion,
                                 const std::string& mapping_path);

// The names of the coordinates in mapping.maps, in its order.
std::vector<std::string> mapping_coordinate_names(const Model& model,
                                                  const ResolvedMapping& mapping);

// Muscle names of a --muscles list: "A,B,C"; empty or "all" means every muscle (an empty
// list). Unknown names are left for compute_motion_series to refuse.
std::vector<std::string> split_muscle_names(const std::string& list);

}  // namespace reconsim
