// The one error type of every ReconSim reader: it carries where the problem is
// (file, line, column; 0 means "unknown") and a message a user understands.
// what() is formatted the way compilers print errors, so the CLI prints it as is:
//   file:line:col: error: message
#pragma once

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

namespace reconsim {

// A file's name, shared by every location in that file: a reader makes one per file
// and each token's location copies a pointer, not the text (large model files hold
// millions of tokens). Reads like a std::string.
class FileName {
 public:
  FileName() = default;
  FileName(std::string name) : name_(std::make_shared<const std::string>(std::move(name))) {}
  FileName(const char* name) : FileName(std::string(name)) {}

  const std::string& str() const { return name_ ? *name_ : empty_name(); }
  operator const std::string&() const { return str(); }
  bool empty() const { return str().empty(); }

  friend bool operator==(const FileName& a, const FileName& b) {
    return a.name_ == b.name_ || a.str() == b.str();
  }
  friend bool operator!=(const FileName& a, const FileName& b) { return !(a == b); }
  friend bool operator==(const FileName& a, const std::string& b) { return a.str() == b; }
  friend bool operator==(const std::string& a, const FileName& b) { return a == b.str(); }
  friend bool operator==(const FileName& a, const char* b) { return a.str() == b; }
  friend std::ostream& operator<<(std::ostream& out, const FileName& f) { return out << f.str(); }

 private:
  static const std::string& empty_name() {
    static const std::string empty;
    return empty;
  }
  std::shared_ptr<const std::string> name_;
};

struct SourceLocation {
  FileName file;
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
