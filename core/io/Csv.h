// CSV fields as RFC 4180 writes them, for every CSV file ReconSim writes (plots,
// motion curves, sweeps, script results): a muscle or curve name with a comma, a
// quote or a line break must still read back as one column.
#pragma once

#include <string>
#include <vector>

namespace reconsim {

// `text` as one CSV field: unchanged unless it holds a comma, a double quote, a
// carriage return or a line feed; then in double quotes, each quote doubled.
std::string csv_field(const std::string& text);

// The fields quoted as needed and joined by commas (no line end).
std::string csv_row(const std::vector<std::string>& fields);

}  // namespace reconsim
