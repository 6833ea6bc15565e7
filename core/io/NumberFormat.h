#pragma once

#include <string>

namespace reconsim {

// The shortest text that reads back as exactly `value` ("0.0707", "1e-07").
// Deterministic, independent of the locale.
std::string format_number(double value);

// Readers turn a number in file units into SI as value / file_units_per_si (for
// degrees: file_units_per_si = 180/pi). The writer's inverse, format_scaled(),
// prints the shortest text t with parse(t) / file_units_per_si == si whenever
// such a text exists among the doubles next to si * file_units_per_si, so that a
// model read from a file, written and read again is bit-for-bit the same (120
// degrees prints as "120", not "119.99999999999999").
double from_file_units(double value, double file_units_per_si);
std::string format_scaled(double si, double file_units_per_si);

}  // namespace reconsim
