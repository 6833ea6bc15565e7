#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "reconsim/io/ModelReader.h"

namespace reconsim {

// The model as `reconsim info --json` reports it. Lengths in metres, forces in
// newtons, angles in degrees (each rotational value's key or "unit" says so).
nlohmann::ordered_json model_to_json(const LoadedModel& loaded);

// The same content as readable text.
void print_model_summary(const LoadedModel& loaded, std::ostream& out);

}  // namespace reconsim
