// Running Lua 5.4 surgery scripts in a sandbox (issue 4): only the base, table,
// string, math and utf8 libraries, `io` and `os` in restricted forms, `require`
// limited to our modules and Lua files beside the script, and limits on time and
// memory. Every call into Lua runs under pcall with a traceback.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

struct lua_State;

namespace reconsim {

struct ScriptOptions {
  std::string output_dir = "out";      // scripts may write only below it
  std::vector<std::string> read_dirs;  // and read below these (plus the script's folder)
  double timeout_seconds = 60.0;       // wall clock, checked every few thousand instructions
  std::size_t max_memory_bytes = std::size_t{1} << 30;
  std::vector<std::string> arguments;  // the script's `arg` table (arg[1], ...)
  std::string default_model;           // what reconsim.load_default() loads
};

struct ScriptResult {
  bool ok = false;
  std::string error;  // "file:line: message" and a traceback when !ok
};

// What the sandbox allows, for the API functions that touch files.
class ScriptSandbox {
 public:
  ScriptSandbox(ScriptOptions options, std::string script_dir);
  const ScriptOptions& options() const { return options_; }
  // Absolute, normalized path if reading (writing) `path` is allowed; throws
  // std::runtime_error naming the path and the rule otherwise.
  std::string readable(const std::string& path) const;
  std::string writable(const std::string& path) const;
  const std::string& script_dir() const { return script_dir_; }

  static ScriptSandbox& of(lua_State* L);  // the sandbox a state runs in

 private:
  ScriptOptions options_;
  std::string script_dir_;
  std::string output_dir_;
};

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
