// The one error type of every ReconSim reader: it carries where the problem is
// (file, line, column; 0 means "unknown") and a message a user understands.
// what() is formatted the way compilers print errors, so the CLI prints it as is:
//   file:line:col: error: message
#pragma once

#include <stdexcept>
#include <string>

namespace reconsim {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when the error concerns the whole file
  int column = 0;  // 1-based; 0 when unknown

  std::string to_string() const;  // "file:line:col", dropping unknown parts
};

class ParseError : public std::runtime_error {
 public:
  ParseError(SourceLocation where, const std::string& message);

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace reconsim
