#include "common/ResourcePaths.h"

#include <cstdlib>
#include <filesystem>

namespace reconsim {

std::string resource_dir() {
  if (const char* env = std::getenv("RECONSIM_RESOURCE_DIR"); env && *env) return env;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "share/reconsim";
  return (exe.parent_path().parent_path() / "share" / "reconsim").lexically_normal().string();
}

std::string default_model_path() {
  return (std::filesystem::path(resource_dir()) / "models" / "lower_limb_1990").string();
}

}  // namespace reconsim
