// Running Lua 5.4 surgery scripts in a sandbox: only the base, table,
// string, math and utf8 libraries, `io` and `os` in restricted forms, `require`,
// `dofile` and `loadfile` limited to Lua text in the allowed folders
// (ScriptSandbox.h: every file a script touches goes through its one gate), and
// limits on time and memory. Every call into Lua runs under pcall with a traceback.
#pragma once

#include <string>

#include "reconsim/script/ScriptOptions.h"
#include "reconsim/script/ScriptSandbox.h"

namespace reconsim {

class ScriptRunner {
 public:
  explicit ScriptRunner(ScriptOptions options);
  ScriptResult run_file(const std::string& path);
  ScriptResult run_string(const std::string& code, const std::string& chunk_name);

  const ScriptOptions& options() const { return options_; }

 private:
  ScriptOptions options_;
};

}  // namespace reconsim
