// The one gate every file access of a script goes through: require,
// dofile, loadfile, io.open, io.lines, model loading and every writer ask the
// sandbox for a path, and open only the path it returns.
//
// A relative path is taken as a script author means it: a file the script writes
// lands in the output folder (--out), and a file it reads is found beside the
// script, as `require` finds modules. The path is then resolved as the kernel
// would resolve it (every symlink followed, dangling ones included), and only a
// result inside an allowed folder is returned.
#pragma once

#include <string>
#include <vector>

#include "reconsim/script/ScriptOptions.h"

struct lua_State;

namespace reconsim {

enum class FileAccess { Read, Write };

class ScriptSandbox {
 public:
  // Writes go below options.output_dir; relative reads start in `script_dir`, and
  // reads may also go below options.read_dirs. The folders are resolved now.
  ScriptSandbox(ScriptOptions options, const std::string& script_dir);
  const ScriptOptions& options() const { return options_; }

  // The absolute, resolved path if the script may read (write) `path`; otherwise
  // std::runtime_error naming the path, the allowed folders and the flag that adds
  // one. Empty paths, NUL bytes and overlong names are refused too.
  std::string resolve(const std::string& path, FileAccess access) const;
  std::string readable(const std::string& path) const { return resolve(path, FileAccess::Read); }
  std::string writable(const std::string& path) const { return resolve(path, FileAccess::Write); }

  const std::string& output_dir() const { return output_dir_; }
  const std::string& script_dir() const { return script_dir_; }
  const std::vector<std::string>& read_dirs() const { return read_dirs_; }

  // The sandbox of the run a Lua state belongs to.
  static const ScriptSandbox& of(lua_State* L);

 private:
  std::string refusal(const std::string& path, FileAccess access, const std::string& why) const;

  ScriptOptions options_;
  std::string output_dir_;
  std::string script_dir_;
  std::vector<std::string> read_dirs_;
};

// `path` made absolute against `base` and resolved like the kernel does: "." and
// ".." taken in order, and each symlink replaced by its target (also a dangling
// one, whose target a write would create). Throws std::runtime_error on a symlink
// loop. Exposed for the tests.
std::string resolve_like_the_kernel(const std::string& path, const std::string& base);

}  // namespace reconsim
