#pragma once

#include <string>

namespace reconsim {

// The folder of shipped resources: $RECONSIM_RESOURCE_DIR if set, else
// <folder of the executable>/../share/reconsim (both the build tree and an
// installation have this layout).
std::string resource_dir();

// The shipped 1990 lower-limb model (a folder).
std::string default_model_path();

}  // namespace reconsim
