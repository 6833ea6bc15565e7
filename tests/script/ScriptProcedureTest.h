// Running the surgery procedures of scripts/ as a user does (`reconsim run` with an
// output folder and no arguments), for the tests that check their results: each script runs twice,
// into out/ and again/, and both runs must succeed and write the same files, byte
// for byte.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim::test {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A CSV as the columns by header name.
inline std::map<std::string, std::vector<double>> read_csv(const std::filesystem::path& path) {
  std::map<std::string, std::vector<double>> columns;
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> names;
  if (std::getline(in, line)) {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) names.push_back(name);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; std::getline(row, cell, ',') && i < names.size(); ++i) {
      columns[names[i]].push_back(std::strtod(cell.c_str(), nullptr));
    }
  }
  return columns;
}

class ScriptProcedureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("reconsim_procedures_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs scripts/NAME.lua twice (out and again), checks both succeed, that the
  // promised files exist and that both runs wrote the same bytes.
  void run(const std::string& name, const std::vector<std::string>& promised) {
    namespace fs = std::filesystem;
    const std::string script = source_dir() + "/scripts/" + name + ".lua";
    ASSERT_TRUE(fs::exists(script)) << script;
    for (const char* folder : {"out", "again"}) {
      const fs::path out = dir_ / folder;
      fs::create_directories(out);
      ScriptOptions options;
      options.default_model = shipped_model_dir();
      options.read_dirs = {shipped_model_dir()};
      options.output_dir = out.string();
      const ScriptResult result = ScriptRunner(options).run_file(script);
      ASSERT_TRUE(result.ok) << result.error;
    }
    for (const auto& file : promised) {
      EXPECT_TRUE(fs::exists(dir_ / "out" / file)) << file;
    }
    std::size_t written = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir_ / "out")) {
      if (!entry.is_regular_file()) continue;
      ++written;
      const fs::path relative = fs::relative(entry.path(), dir_ / "out");
      EXPECT_EQ(read_text(entry.path()), read_text(dir_ / "again" / relative))
          << relative << " differs between two runs";
    }
    std::size_t again = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir_ / "again")) {
      if (entry.is_regular_file()) ++again;
    }
    EXPECT_EQ(written, again);
  }
  std::map<std::string, std::vector<double>> csv(const std::string& name) {
    return read_csv(dir_ / "out" / name);
  }
  nlohmann::json json(const std::string& name) {
    return nlohmann::json::parse(read_text(dir_ / "out" / name));
  }

  std::filesystem::path dir_;
};

}  // namespace reconsim::test
