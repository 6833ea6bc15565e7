// Paths the tests use, from compile definitions set in tests/CMakeLists.txt.
#pragma once

#include <string>

namespace reconsim::test {

inline std::string source_dir() { return RECONSIM_SOURCE_DIR; }
inline std::string fixture_dir() { return RECONSIM_FIXTURE_DIR; }
inline std::string shared_data_dir() { return RECONSIM_SHARED_DATA_DIR; }
inline std::string shipped_model_dir() {
  return source_dir() + "/resources/models/lower_limb_1990";
}
inline std::string shipped_joint_file() { return shipped_model_dir() + "/lower_limb_1990.jnt"; }
inline std::string shipped_muscle_file() { return shipped_model_dir() + "/lower_limb_1990.msl"; }
inline std::string fixture_1990_joint_file() {
  return fixture_dir() + "/delp1990/lower_limb_1990.jnt";
}
inline std::string fixture_1990_muscle_file() {
  return fixture_dir() + "/delp1990/lower_limb_1990.msl";
}

}  // namespace reconsim::test
