// Every script in scripts/ run exactly as the README shows it, `reconsim run
// scripts/X.lua --out DIR` with no further arguments, from another folder (issue
// 15, item 2): it succeeds, its files land in DIR (among them X.json, the summary
// each procedure writes), and nothing is written to the current folder.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/TestPaths.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shipped_scripts() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(test::source_dir() + "/scripts")) {
    if (entry.path().extension() == ".lua") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedScript : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScript, RunsWithOnlyAnOutputFolderAndWritesThere) {
  const fs::path dir = fs::temp_directory_path() /
                       ("reconsim_shipped_" + std::to_string(::getpid()) + "_" + GetParam());
  fs::remove_all(dir);
  fs::create_directories(dir / "cwd");
  const fs::path results = dir / "results";
  const std::string script = test::source_dir() + "/scripts/" + GetParam() + ".lua";
  // From dir/cwd, with the output folder given relative to it, as a user types it.
  const std::string command = "cd '" + (dir / "cwd").string() + "' && '" + RECONSIM_EXECUTABLE +
                              "' run '" + script + "' --out ../results >'" +
                              (dir / "stdout").string() + "' 2>'" + (dir / "stderr").string() +
                              "'";
  const int raw = std::system(command.c_str());
  std::ifstream err(dir / "stderr");
  std::stringstream message;
  message << err.rdbuf();
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << command << "\n" << message.str();

  EXPECT_TRUE(fs::is_empty(dir / "cwd")) << "the script wrote into the current folder";
  const fs::path summary = results / (GetParam() + ".json");
  ASSERT_TRUE(fs::exists(summary)) << summary;
  std::ifstream in(summary);
  EXPECT_NO_THROW((void)nlohmann::json::parse(in)) << summary;
  std::size_t csv = 0;
  for (const auto& entry : fs::recursive_directory_iterator(results)) {
    if (entry.path().extension() == ".csv") ++csv;
  }
  EXPECT_GT(csv, 0u) << "no CSV results in " << results;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scripts, ShippedScript, ::testing::ValuesIn(shipped_scripts()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace reconsim
