// The one place the command line prints an error, so that each reads
// "reconsim: error: MESSAGE" once. The rule that keeps it once: an exception's
// text is the message alone, never labelled "error:" by whoever throws it; only a
// reader's ParseError is a whole compiler-style line ("file:line:col: error:
// message", io/ParseError.h), printed as it is.
#include <iostream>

#include "cli/Commands.h"
#include "reconsim/io/ParseError.h"

namespace reconsim {

void print_error(const std::exception& error) {
  if (dynamic_cast<const ParseError*>(&error)) {
    std::cerr << error.what() << "\n";
  } else {
    std::cerr << "reconsim: error: " << error.what() << "\n";
  }
}

}  // namespace reconsim
