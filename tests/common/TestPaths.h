// Paths the tests use, from compile definitions set in tests/CMakeLists.txt.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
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

// An empty folder for the running test, unique to this process and test; the
// caller removes it in TearDown.
inline std::filesystem::path fresh_test_dir(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (prefix + "_" + std::to_string(::getpid()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Whether a temporary file of write_file_atomically (io/AtomicFile.h) for `target`,
// ".NAME.tmp-XXXXXX" beside it, was left behind.
inline bool temporary_left_for(const std::filesystem::path& target) {
  const std::string prefix = "." + target.filename().string().substr(0, 200) + ".tmp-";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(target.parent_path(), error)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// A file's bytes ("" when it cannot be read).
inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace reconsim::test
