// Every Lua function that takes a table of options refuses a key it does not know,
// naming the function, the key, the closest accepted key and all of them. The
// functions are those the core declares and the libraries `reconsim run` opens, so a
// function added there without a way to call it here fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "cli/CommandLine.h"
#include "common/TestPaths.h"
#include "reconsim/script/LuaTableKeys.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

// A call of each declared table, `%s` standing for the entries under test. Nested
// tables sit in an outer call that is valid up to them.
const std::map<std::string, std::string> kCalls = {
    {"Model:sweep", "m:sweep{%s}"},
    {"Model:add_point", "m:add_point('SOL', 1, {%s})"},
    {"Model:transfer", "m:transfer('SOL', {%s})"},
    {"Model:osteotomy", "m:osteotomy{%s}"},
    {"Model:osteotomy rotate",
     "m:osteotomy{segment = 'femur', point = {0, -0.2, 0}, normal = {0, 1, 0}, rotate = {%s}}"},
    {"Model:add_wrap", "m:add_wrap('SOL', {%s})"},
    {"Model:set_wrap_size", "m:set_wrap_size('none', {%s})"},
    {"Model:set_wrap_placement", "m:set_wrap_placement('none', {%s})"},
    {"rs.render", "rs.render{%s}"},
    {"rs.animate", "rs.animate{%s}"},
    {"rs.plot", "rs.plot{%s}"},
    {"rs.plot_data", "rs.plot_data{%s}"},
    {"rs.motion", "rs.motion{%s}"},
    {"rs.motion mapping entry",
     "rs.motion{model = m, file = DIR .. '/small.mot', mapping = {knee = {'knee_angle', %s}}}"},
};

std::string joined(const std::vector<std::string>& keys) {
  std::string text;
  for (const std::string& k : keys) text += (text.empty() ? "" : ", ") + k;
  return text;
}

// A likely typo of `key`: two neighbouring letters swapped, near the end.
std::string typo_of(const std::string& key) {
  std::string typo = key;
  for (std::size_t i = typo.size() - 1; i > 0; --i) {
    if (typo[i] != typo[i - 1]) {
      std::swap(typo[i], typo[i - 1]);
      break;
    }
  }
  return typo;
}

class LuaTableKeysTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_table_keys");
    // A two-frame motion for rs.motion's mapping entries.
    std::ofstream(dir_ / "small.mot") << "small\nversion=1\nnRows=2\nnColumns=2\ninDegrees=yes\n"
                                         "endheader\ntime\tknee\n0\t-10\n0.01\t-20\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The error of running `call` with `entries` in its table.
  std::string error_of(const std::string& function, const std::string& entries) {
    const std::string& call = kCalls.at(function);
    const std::size_t at = call.find("%s");
    const std::string code =
        std::string("local rs = require('reconsim')\nlocal m = rs.load_default()\n") +
        "local DIR = '" + dir_.string() + "'\n" + call.substr(0, at) + entries +
        call.substr(at + 2) + "\n";
    ScriptOptions options;
    options.output_dir = dir_.string();
    options.default_model = test::shipped_joint_file();
    options.libraries = program_lua_libraries();
    ScriptRunner runner(options);
    std::ofstream((dir_ / "call.lua").string()) << code;
    const ScriptResult result = runner.run_file((dir_ / "call.lua").string());
    EXPECT_FALSE(result.ok) << function << " accepted " << entries;
    return result.error;
  }

  fs::path dir_;
};

TEST_F(LuaTableKeysTest, EveryDeclaredFunctionCanBeCalledHere) {
  const std::vector<LuaTableKeys> all = program_lua_table_keys();
  EXPECT_GE(all.size(), kCalls.size()) << "a function of this test is no longer declared";
  for (const LuaTableKeys& table : all) {
    EXPECT_TRUE(kCalls.count(table.function))
        << table.function << " takes a table, but this test does not know how to call it";
    EXPECT_FALSE(table.keys.empty()) << table.function;
  }
}

TEST_F(LuaTableKeysTest, EveryFunctionNamesAMisspeltKeyAndTheKeyMeant) {
  for (const LuaTableKeys& table : program_lua_table_keys()) {
    if (!kCalls.count(table.function)) continue;  // the test above fails
    // The function's first word is in every message: "Model:sweep", "rs.motion".
    const std::string owner = table.function.substr(0, table.function.find(' '));
    for (const std::string& key : table.keys) {
      const std::string typo = typo_of(key);
      const std::string error = error_of(table.function, typo + " = true");
      EXPECT_NE(error.find(owner), std::string::npos) << error;
      EXPECT_NE(error.find("unknown key '" + typo + "' (did you mean '" + key + "'?)"),
                std::string::npos)
          << table.function << ", " << typo << ": " << error;
      EXPECT_NE(error.find("; it takes " + joined(table.keys)), std::string::npos) << error;
    }
    // A word that is no key's typo is named with the list, without a guess.
    const std::string error = error_of(table.function, "zzzzzzzzzzzz = 1");
    EXPECT_NE(error.find("unknown key 'zzzzzzzzzzzz'; it takes " + joined(table.keys)),
              std::string::npos)
        << table.function << ": " << error;
  }
}

TEST_F(LuaTableKeysTest, EveryRenamedKeySaysItsNewName) {
  int checked = 0;
  for (const LuaTableKeys& table : program_lua_table_keys()) {
    if (!kCalls.count(table.function)) continue;
    for (const RenamedLuaKey& renamed : renamed_lua_keys()) {
      if (std::find(table.keys.begin(), table.keys.end(), renamed.new_key) == table.keys.end()) {
        continue;
      }
      const std::string error = error_of(table.function, std::string(renamed.old_key) + " = 1");
      const std::string owner = table.function.substr(0, table.function.find(' '));
      EXPECT_NE(error.find(owner), std::string::npos) << error;
      EXPECT_NE(error.find(": '" + std::string(renamed.old_key) + "' is now '" + renamed.new_key +
                           "' (Lua API " + renamed.version + ")"),
                std::string::npos)
          << error;
      ++checked;
    }
  }
  EXPECT_GE(checked, 8);  // coordinate in sweep, plot, plot_data, animate; moment_coordinate
}

// A documented function whose signature shows a table of options (`{key =, ...}`)
// declares its keys, and the keys the signature shows are among them: a function
// documented without a declaration is caught here.
TEST(LuaTableKeys, EveryDocumentedTableOfOptionsIsDeclared) {
  const std::vector<LuaTableKeys> all = program_lua_table_keys();
  // Tables of data, not options (LuaTableKeys.h): m:set{NAME = value}.
  const std::set<std::string> data = {"Model:set"};
  const std::regex heading(R"(^#+ `(reconsim|Model)([.:])([A-Za-z_]+)(.*))");
  const std::regex key(R"(\b([a-z_]+) =)");
  int checked = 0;
  for (const char* doc : {"/docs/lua-api.md", "/docs/plots.md", "/docs/motions.md"}) {
    std::ifstream in(test::source_dir() + doc);
    ASSERT_TRUE(in.good()) << doc;
    for (std::string line; std::getline(in, line);) {
      std::smatch match;
      if (!std::regex_search(line, match, heading)) continue;
      const std::string function =
          (match[1] == "reconsim" ? "rs" : "Model") + std::string(match[2]) + std::string(match[3]);
      const std::string rest = match[4];
      // The table's keys: `name =` inside the outermost braces of the signature.
      const std::size_t open = rest.find('{');
      if (open == std::string::npos || data.count(function)) continue;
      std::vector<std::string> shown;
      const std::string inside = rest.substr(open);
      for (auto it = std::sregex_iterator(inside.begin(), inside.end(), key);
           it != std::sregex_iterator(); ++it) {
        shown.push_back((*it)[1]);
      }
      if (shown.empty()) continue;  // {x, y, z}: a vector
      const auto declared = std::find_if(
          all.begin(), all.end(), [&](const LuaTableKeys& t) { return t.function == function; });
      if (declared == all.end()) {
        ADD_FAILURE() << doc << ": " << function
                      << " takes a table of options but declares no keys (LuaTableKeys.h)";
        continue;
      }
      for (const std::string& k : shown) {
        EXPECT_NE(std::find(declared->keys.begin(), declared->keys.end(), k), declared->keys.end())
            << doc << ": " << function << " shows the key " << k << ", which it does not take";
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 6);
}

TEST(LuaTableKeys, TheClosestKeyIsALikelyTypoOrNone) {
  const std::vector<std::string> keys = {"coordinate", "from", "to", "step", "group"};
  EXPECT_EQ(closest_key("corod", keys), "coordinate");  // the issue's example
  EXPECT_EQ(closest_key("coordiante", keys), "coordinate");
  EXPECT_EQ(closest_key("stpe", keys), "step");
  EXPECT_EQ(closest_key("too", keys), "to");
  EXPECT_EQ(closest_key("colour", keys), "");
  EXPECT_EQ(closest_key("ot", keys), "to");
  EXPECT_EQ(closest_key("poinst", {"point", "points"}), "points");  // as long as the key
  EXPECT_EQ(closest_key("pont", {"point", "points"}), "point");
  EXPECT_EQ(closest_key("x", keys), "");  // two edits from "to": another word
  EXPECT_EQ(closest_key("anything", {}), "");
}

}  // namespace
}  // namespace reconsim
