#include "reconsim/io/NumberFormat.h"

#include <charconv>
#include <cmath>

namespace reconsim {

std::string format_number(double value) {
  if (value == 0.0) return "0";  // also turns -0 into 0
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

double from_file_units(double value, double file_units_per_si) {
  return file_units_per_si == 1.0 ? value : value / file_units_per_si;
}

std::string format_scaled(double si, double file_units_per_si) {
  if (file_units_per_si == 1.0) return format_number(si);
  const double nearest = si * file_units_per_si;
  std::string best;
  // The exact inverse, if there is one, lies within a few units in the last place.
  double candidate = nearest;
  for (int step = 0; step < 4; ++step) candidate = std::nextafter(candidate, -INFINITY);
  for (int step = 0; step < 9; ++step, candidate = std::nextafter(candidate, INFINITY)) {
    if (from_file_units(candidate, file_units_per_si) != si) continue;
    std::string text = format_number(candidate);
    if (best.empty() || text.size() < best.size()) best = std::move(text);
  }
  return best.empty() ? format_number(nearest) : best;
}

}  // namespace reconsim
