#include "cli/MotionArguments.h"

#include <filesystem>

namespace reconsim {

CoordinateMapping choose_mapping(const Model& model, const Motion& motion,
                                 const std::string& mapping_path) {
  if (!mapping_path.empty()) return read_coordinate_mapping(mapping_path);
  for (const std::string& column : motion.names) {
    if (model.find_coordinate(column) >= 0) {
      CoordinateMapping identity;
      identity.name = "identity by name";
      return identity;
    }
  }
  return opensim_gait_to_lower_limb_1990();
}

std::vector<std::string> mapping_warnings(const ResolvedMapping& mapping,
                                          const std::string& motion_name) {
  std::vector<std::string> warnings;
  auto joined = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
    return text;
  };
  if (!mapping.unused.empty()) {
    warnings.push_back(motion_name + ": warning: " + std::to_string(mapping.unused.size()) +
                       " column(s) drive nothing in the model: " + joined(mapping.unused));
  }
  if (!mapping.skipped.empty()) {
    warnings.push_back(motion_name + ": warning: optional mapping entries without a column: " +
                       joined(mapping.skipped));
  }
  if (!mapping.locked.empty()) {
    warnings.push_back(motion_name + ": warning: mapped onto locked coordinates, not driven: " +
                       joined(mapping.locked));
  }
  return warnings;
}

std::vector<std::string> clamping_warnings(const std::vector<std::string>& coordinates,
                                           const std::vector<int>& clamped_frames,
                                           std::size_t frame_count) {
  std::vector<std::string> warnings;
  for (std::size_t k = 0; k < coordinates.size() && k < clamped_frames.size(); ++k) {
    if (clamped_frames[k] == 0) continue;
    warnings.push_back("warning: " + coordinates[k] + " is outside its range in " +
                       std::to_string(clamped_frames[k]) + " of " + std::to_string(frame_count) +
                       " frames; clamped to the range there");
  }
  return warnings;
}

std::vector<int> clamped_frame_counts(const Model& model, const Motion& motion,
                                      const ResolvedMapping& mapping) {
  std::vector<int> counts(mapping.maps.size(), 0);
  for (std::size_t k = 0; k < mapping.maps.size(); ++k) {
    const ResolvedMap& map = mapping.maps[k];
    for (std::size_t f = 0; f < motion.frame_count(); ++f) {
      if (mapping.coordinate_value(model, motion, map, f) != map.unclamped(motion, f)) {
        ++counts[k];
      }
    }
  }
  return counts;
}

std::vector<std::string> mapping_coordinate_names(const Model& model,
                                                  const ResolvedMapping& mapping) {
  std::vector<std::string> names;
  for (const ResolvedMap& map : mapping.maps) {
    names.push_back(model.coordinates[map.coordinate].name);
  }
  return names;
}

namespace {

std::string series_label(const std::string& quantity) {
  const std::optional<MotionQuantity> q = parse_motion_quantity(quantity);
  if (!q) return quantity;
  switch (q->kind) {
    case MotionQuantity::Kind::Engine:
      return quantity_label(q->engine);
    case MotionQuantity::Kind::LengthNormalized:
      return "normalized muscle-tendon length";
    case MotionQuantity::Kind::Velocity:
      return "muscle-tendon velocity";
    case MotionQuantity::Kind::VelocityNormalized:
      return "normalized muscle-tendon velocity";
  }
  return quantity;
}

}  // namespace

PlotData motion_plot_data(const MotionSeries& series, const std::string& motion_name) {
  PlotData data;
  const std::string label = series_label(series.quantity);
  data.title = label + " along " + std::filesystem::path(motion_name).filename().string();
  data.x_label = "time (s)";
  data.y_label = label + (series.unit.empty() ? "" : " (" + series.unit + ")");
  for (std::size_t c = 0; c < series.labels.size(); ++c) {
    PlotCurve curve;
    curve.label = series.labels[c];
    curve.x = series.time;
    curve.y = series.values[c];
    data.curves.push_back(std::move(curve));
  }
  return data;
}

std::vector<std::string> split_muscle_names(const std::string& list) {
  std::vector<std::string> names;
  if (list == "all") return names;
  for (std::size_t begin = 0; begin < list.size();) {
    std::size_t end = list.find(',', begin);
    if (end == std::string::npos) end = list.size();
    std::string name = list.substr(begin, end - begin);
    while (!name.empty() && name.front() == ' ') name.erase(name.begin());
    while (!name.empty() && name.back() == ' ') name.pop_back();
    if (!name.empty()) names.push_back(name);
    begin = end + 1;
  }
  return names;
}

}  // namespace reconsim
