// What `reconsim motion`, `reconsim animate --motion` and rs.motion share: which mapping
// plays a motion through a model when the user names none, the warnings a played motion
// gives, and the plot of a quantity over the motion's time.
#pragma once

#include <string>
#include <vector>

#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/model/Model.h"
#include "reconsim/plot/MotionSeries.h"
#include "reconsim/plot/PlotData.h"

namespace reconsim {

// The mapping read from `mapping_path`, or with none named: identity by name when some
// column of the motion names a coordinate of the model (an OpenSim walk through an OpenSim
// model), else the built-in OpenSim gait -> 1990 lower limb mapping (the walk through the
// shipped model, whose coordinates have none of the walk's names).
CoordinateMapping choose_mapping(const Model& model, const Motion& motion,
                                 const std::string& mapping_path);

// "warning: ..." lines: motion columns that drive nothing, optional entries skipped,
// entries onto locked coordinates.
std::vector<std::string> mapping_warnings(const ResolvedMapping& mapping,
                                          const std::string& motion_name);
// "warning: ..." lines for the coordinates a motion drove out of their range (clamped).
std::vector<std::string> clamping_warnings(const std::vector<std::string>& coordinates,
                                           const std::vector<int>& clamped_frames,
                                           std::size_t frame_count);
// How many frames drive each mapped coordinate out of its clamped range, in the order of
// mapping.maps (what MotionSeries::clamped_frames holds, without evaluating muscles).
std::vector<int> clamped_frame_counts(const Model& model, const Motion& motion,
                                      const ResolvedMapping& mapping);
// The names of the coordinates in mapping.maps, in its order.
std::vector<std::string> mapping_coordinate_names(const Model& model,
                                                  const ResolvedMapping& mapping);

// The curves of a series over time (seconds on x), ready for render::write_plot.
PlotData motion_plot_data(const MotionSeries& series, const std::string& motion_name);

// Muscle names of a --muscles list: "A,B,C"; empty or "all" means every muscle (an empty
// list). Unknown names are left for compute_motion_series to refuse.
std::vector<std::string> split_muscle_names(const std::string& list);

}  // namespace reconsim
