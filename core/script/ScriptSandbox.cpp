#include "reconsim/script/ScriptSandbox.h"

#include <climits>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace reconsim {

namespace fs = std::filesystem;

namespace {

// Longer names than the kernel takes are refused before the file system sees them.
constexpr std::size_t kMaxPathBytes = PATH_MAX;
constexpr std::size_t kMaxNameBytes = NAME_MAX;
// As the kernel: a chain of more symlinks than this is taken for a loop.
constexpr int kMaxSymlinks = 40;

bool is_inside(const fs::path& path, const fs::path& folder) {
  auto p = path.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++p) {
    if (f->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *f) return false;
  }
  return true;
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

}  // namespace

std::string resolve_like_the_kernel(const std::string& path, const std::string& base) {
  // The components still to walk, the first at the back.
  std::vector<fs::path> pending;
  const auto push_front = [&](const fs::path& p) {
    std::vector<fs::path> parts(p.begin(), p.end());
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) pending.push_back(*it);
  };
  fs::path start = fs::path(path).is_absolute() ? fs::path(path) : fs::path(base) / path;
  if (!start.is_absolute()) start = fs::current_path() / start;
  push_front(start);  // the base is walked too: it may hold symlinks
  fs::path resolved = "/";
  int symlinks = 0;
  while (!pending.empty()) {
    const fs::path part = pending.back();
    pending.pop_back();
    if (part.empty() || part == "." || part == "/") continue;
    if (part == "..") {
      resolved = resolved.parent_path();
      continue;
    }
    const fs::path next = resolved / part;
    std::error_code error;
    const fs::file_status status = fs::symlink_status(next, error);
    if (!error && fs::is_symlink(status)) {
      if (++symlinks > kMaxSymlinks) {
        throw std::runtime_error(quoted(path) + ": too many levels of symbolic links");
      }
      const fs::path target = fs::read_symlink(next, error);
      if (error) throw std::runtime_error(quoted(path) + ": " + error.message());
      if (target.is_absolute()) resolved = "/";
      push_front(target);
      continue;
    }
    resolved = next;
  }
  return resolved.lexically_normal().string();
}

ScriptSandbox::ScriptSandbox(ScriptOptions options, const std::string& script_dir)
    : options_(std::move(options)) {
  const std::string here = fs::current_path().string();
  output_dir_ = resolve_like_the_kernel(options_.output_dir, here);
  script_dir_ = resolve_like_the_kernel(script_dir, here);
  for (const std::string& folder : options_.read_dirs) {
    read_dirs_.push_back(resolve_like_the_kernel(folder, here));
  }
}

std::string ScriptSandbox::refusal(const std::string& path, FileAccess access,
                                   const std::string& why) const {
  std::string message = (access == FileAccess::Write ? "writing " : "reading ") + path +
                        " is not allowed: " + why;
  if (access == FileAccess::Write) {
    message += "scripts write only below " + output_dir_ +
               " (the output folder; relative paths land there; choose it with --out DIR)";
  } else {
    message += "scripts read only below their own folder " + script_dir_ +
               " (relative paths start there), the output folder " + output_dir_;
    for (const std::string& folder : read_dirs_) message += ", " + folder;
    message += " and the folders given with --read DIR";
  }
  return message;
}

std::string ScriptSandbox::resolve(const std::string& path, FileAccess access) const {
  const std::string shown = path.find('\0') == std::string::npos
                                ? path
                                : path.substr(0, path.find('\0')) + "\\0...";
  if (path.empty()) throw std::runtime_error(refusal("''", access, "the path is empty; "));
  if (path.find('\0') != std::string::npos) {
    throw std::runtime_error(refusal(shown, access, "a path may not hold a NUL byte; "));
  }
  if (path.size() > kMaxPathBytes) {
    throw std::runtime_error(refusal(path.substr(0, 40) + "...", access,
                                     "the path is longer than " +
                                         std::to_string(kMaxPathBytes) + " bytes; "));
  }
  for (const fs::path& part : fs::path(path)) {
    if (part.native().size() > kMaxNameBytes) {
      throw std::runtime_error(refusal(path.substr(0, 40) + "...", access,
                                       "a name in it is longer than " +
                                           std::to_string(kMaxNameBytes) + " bytes; "));
    }
  }
  const std::string& base = access == FileAccess::Write ? output_dir_ : script_dir_;
  std::string full;
  try {
    full = resolve_like_the_kernel(path, base);
  } catch (const std::exception& error) {
    throw std::runtime_error(refusal(path, access, std::string(error.what()) + "; "));
  }
  if (is_inside(full, output_dir_)) return full;
  if (access == FileAccess::Read) {
    if (is_inside(full, script_dir_)) return full;
    for (const std::string& folder : read_dirs_) {
      if (is_inside(full, folder)) return full;
    }
  }
  // Name the resolved path when symlinks made it differ from what was written.
  const fs::path written = fs::path(path).is_absolute() ? fs::path(path) : fs::path(base) / path;
  const std::string why =
      written.lexically_normal() == fs::path(full) ? "" : "it leads to " + full + "; ";
  throw std::runtime_error(refusal(path, access, why));
}

}  // namespace reconsim
