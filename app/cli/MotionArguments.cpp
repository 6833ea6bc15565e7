#include "cli/MotionArguments.h"

namespace reconsim {

CoordinateMapping choose_mapping(const Model& model, const Motion& motion,
                                 const std::string& mapping_path) {
  if (!mapping_path.empty()) return read_coordinate_mapping(mapping_path);
  return default_coordinate_mapping(model, motion);
}

std::vector<std::string> mapping_coordinate_names(const Model& model,
                                                  const ResolvedMapping& mapping) {
  std::vector<std::string> names;
  for (const ResolvedMap& map : mapping.maps) {
    names.push_back(model.coordinates[map.coordinate].name);
  }
  return names;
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
