// docs/lua-api.md documents every function scripts can call, the picture library's
// (core/render/lua) included, and nothing else; the Lua tests in tests/lua/ call every
// one of them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "common/TestPaths.h"
#include "reconsim/script/LuaApi.h"
#include "reconsim/script/LuaLibrary.h"
#ifdef RECONSIM_HAVE_RENDER
#include "reconsim/render/lua/LuaRenderLibrary.h"
#endif

namespace reconsim {
namespace {

// Every name docs/lua-api.md documents, from its headings: "### `Model:set(name, value)`
// and `Model:set{name = value, ...}`" documents Model:set, "### `reconsim.plot{...}`" the
// picture library's reconsim.plot. Each with the part ("## ...") it is documented in.
std::map<std::string, std::string> documented_names() {
  std::ifstream in(test::source_dir() + "/docs/lua-api.md");
  EXPECT_TRUE(in.good()) << "docs/lua-api.md is missing";
  const std::regex name(R"(`((reconsim|Model|Muscle)[.:][A-Za-z_]+))");
  std::map<std::string, std::string> names;
  std::string part;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) part = line.substr(3);
    if (line.rfind("### ", 0) != 0) continue;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), name);
         it != std::sregex_iterator(); ++it) {
      names.emplace((*it)[1], part);
    }
  }
  return names;
}

bool in_pictures(const std::string& part) {
  return part.rfind("Pictures", 0) == 0;
}

// What scripts can call: the core's names and, where the render layer is built, the
// picture library's (core/render/lua), as `reconsim run` opens it.
std::vector<std::string> exported_names() {
  std::vector<std::string> names = lua_api_names();
#ifdef RECONSIM_HAVE_RENDER
  for (const LuaModuleFunction& f : render::picture_lua_library().functions) {
    names.push_back("reconsim." + f.name);
  }
#endif
  return names;
}

TEST(LuaApiReference, EveryExportedNameIsDocumentedAndEveryDocumentedNameExists) {
  const std::map<std::string, std::string> documented = documented_names();
  const std::vector<std::string> exported_list = exported_names();
  const std::set<std::string> exported(exported_list.begin(), exported_list.end());
  EXPECT_GT(exported.size(), 20u);
  for (const std::string& name : exported) {
    EXPECT_TRUE(documented.count(name)) << name << " is not documented in docs/lua-api.md";
  }
  int pictures = 0;
  for (const auto& [name, part] : documented) {
    if (in_pictures(part)) ++pictures;
#ifndef RECONSIM_HAVE_RENDER
    if (in_pictures(part)) continue;  // the picture library is not built here
#endif
    EXPECT_TRUE(exported.count(name)) << name << " is documented but does not exist";
  }
  EXPECT_EQ(pictures, 3) << "reconsim.render, reconsim.animate and reconsim.plot";
}

#ifdef RECONSIM_HAVE_RENDER
// The picture library's functions are documented in "Pictures", the core's elsewhere,
// and a script that lacks the library is told the library of each (LuaLibrary.h).
TEST(LuaApiReference, ThePicturesPartDocumentsThePictureLibraryExactly) {
  std::set<std::string> library;
  for (const LuaModuleFunction& f : render::picture_lua_library().functions) {
    library.insert("reconsim." + f.name);
  }
  std::set<std::string> pictures;
  for (const auto& [name, part] : documented_names()) {
    if (in_pictures(part)) pictures.insert(name);
  }
  EXPECT_EQ(pictures, library);
  std::set<std::string> named;
  for (const LuaLibraryFunctionName& n : lua_library_function_names()) {
    named.insert(std::string("reconsim.") + n.function);
  }
  EXPECT_EQ(named, library);
}
#endif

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
  for (const std::string& name : exported_names()) {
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
