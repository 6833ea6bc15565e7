#include "reconsim/render/Highlight.h"

#include <cstdlib>
#include <stdexcept>

#include "reconsim/model/NameSuggestion.h"

namespace reconsim::render {

std::vector<HighlightEntry> parse_highlight(const Model& model,
                                            const std::vector<std::string>& names) {
  std::vector<HighlightEntry> entries;
  for (const std::string& name : names) {
    HighlightEntry entry;
    std::string muscle = name;
    const std::size_t colon = name.rfind(':');
    if (colon != std::string::npos) {
      muscle = name.substr(0, colon);
      const std::string number = name.substr(colon + 1);
      char* end = nullptr;
      const long k = std::strtol(number.c_str(), &end, 10);
      if (number.empty() || *end != '\0' || k < 1) {
        throw std::invalid_argument("highlight '" + name +
                                    "': expected MUSCLE or MUSCLE:POINT with POINT from 1");
      }
      entry.point = static_cast<int>(k - 1);
    }
    entry.muscle = model.find_muscle(muscle);
    if (entry.muscle < 0) {
      throw std::invalid_argument("highlight: " +
                                  unknown_name_message(model, ModelNameKind::Muscle, muscle));
    }
    if (entry.point >= static_cast<int>(model.muscles[entry.muscle].points.size())) {
      throw std::invalid_argument("highlight '" + name + "': " + muscle + " has " +
                                  std::to_string(model.muscles[entry.muscle].points.size()) +
                                  " path points");
    }
    entries.push_back(entry);
  }
  return entries;
}

}  // namespace reconsim::render
