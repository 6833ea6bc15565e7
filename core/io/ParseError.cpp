#include "reconsim/io/ParseError.h"

namespace reconsim {

std::string SourceLocation::to_string() const {
  std::string text = file.empty() ? std::string("<input>") : file.str();
  if (line > 0) {
    text += ":" + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
  }
  return text;
}

namespace {
std::string format_error(const SourceLocation& where, const std::string& message) {
  return where.to_string() + ": error: " + message;
}
}  // namespace

ParseError::ParseError(SourceLocation where, const std::string& message)
    : std::runtime_error(format_error(where, message)),
      where_(std::move(where)),
      message_(message) {}

}  // namespace reconsim
