// docs/lua-api.md documents every function scripts can call, and nothing else.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "common/TestPaths.h"
#include "script/LuaApi.h"

namespace reconsim {
namespace {

std::set<std::string> documented_names() {
  std::ifstream in(test::source_dir() + "/docs/lua-api.md");
  EXPECT_TRUE(in.good()) << "docs/lua-api.md is missing";
  // Headings like "### `Model:set(name, value)` and ..." or "### `Muscle.max_force`".
  const std::regex heading(R"(^### `((reconsim|Model|Muscle)[.:][A-Za-z_]+))");
  std::set<std::string> names;
  for (std::string line; std::getline(in, line);) {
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

}  // namespace
}  // namespace reconsim
