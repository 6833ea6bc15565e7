// docs/lua-api.md documents every function scripts can call, and nothing else;
// the Lua tests in tests/lua/ call every one of them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "common/TestPaths.h"
#include "reconsim/script/LuaApi.h"

namespace reconsim {
namespace {

std::set<std::string> documented_names() {
  std::ifstream in(test::source_dir() + "/docs/lua-api.md");
  EXPECT_TRUE(in.good()) << "docs/lua-api.md is missing";
  // Headings like "### `Model:set(name, value)` and ..." or "### `Muscle.max_force`".
  const std::regex heading(R"(^### `((reconsim|Model|Muscle)[.:][A-Za-z_]+))");
  std::set<std::string> names;
  for (std::string line; std::getline(in, line);) {
    // What the reconsim program adds to the module (rs.render, ...) is documented
    // after this heading; tests/lua/render_images.lua checks it, through the program.
    if (line.rfind("## Pictures", 0) == 0) break;
    std::smatch match;
    if (std::regex_search(line, match, heading)) names.insert(match[1]);
  }
  return names;
}

TEST(LuaApiReference, EveryExportedNameIsDocumentedAndEveryDocumentedNameExists) {
  const std::set<std::string> documented = documented_names();
  const std::vector<std::string> exported_list = lua_api_names();
  const std::set<std::string> exported(exported_list.begin(), exported_list.end());
  EXPECT_GT(exported.size(), 20u);
  for (const std::string& name : exported) {
    EXPECT_TRUE(documented.count(name)) << name << " is not documented in docs/lua-api.md";
  }
  for (const std::string& name : documented) {
    EXPECT_TRUE(exported.count(name)) << name << " is documented but does not exist";
  }
}

std::string lua_tests_text() {
  std::string all;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_dir() + "/tests/lua")) {
    if (entry.path().extension() != ".lua") continue;
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    all += text.str();
  }
  return all;
}

TEST(LuaApiReference, TheLuaTestsUseEveryExportedName) {
  const std::string tests = lua_tests_text();
  ASSERT_FALSE(tests.empty());
  for (const std::string& name : lua_api_names()) {
    // "reconsim.load" as rs.load or reconsim.load; "Model:set" and "Muscle.max_force"
    // as :set or .max_force on any object.
    const std::size_t split = name.find_first_of(".:");
    const std::string owner = name.substr(0, split);
    const std::string member = name.substr(split + 1);
    const std::string pattern = owner == "reconsim" ? "\\b(rs|reconsim)\\." + member + "\\b"
                                                    : "[.:]" + member + "\\b";
    EXPECT_TRUE(std::regex_search(tests, std::regex(pattern)))
        << name << " is not used by any test in tests/lua/";
  }
}

}  // namespace
}  // namespace reconsim
