// docs/glossary.md names every Lua table key and every CLI flag: the registry of
// table keys (LuaTableKeys.h) and the program's command line (CommandLine.h) are
// walked, and whatever the glossary lacks is named.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cli/CommandLine.h"
#include "common/TestPaths.h"
#include "reconsim/script/LuaTableKeys.h"

namespace reconsim {
namespace {

// The `code` spans of one column of the glossary's table whose header has `header`
// in that column.
std::set<std::string> column_names(const std::string& header_of_table,
                                   const std::string& column_header) {
  std::ifstream in(test::source_dir() + "/docs/glossary.md");
  EXPECT_TRUE(in.good()) << "docs/glossary.md is missing";
  std::set<std::string> names;
  int column = -1;
  const auto cells = [](const std::string& line) {
    std::vector<std::string> parts;
    std::size_t begin = line.find('|') + 1;
    for (std::size_t end; (end = line.find('|', begin)) != std::string::npos; begin = end + 1) {
      parts.push_back(line.substr(begin, end - begin));
    }
    return parts;
  };
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|", 0) != 0) {
      column = -1;  // a table ends at its first other line
      continue;
    }
    const std::vector<std::string> row = cells(line);
    if (column < 0) {
      if (line.find(header_of_table) == std::string::npos) continue;
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (row[i].find(column_header) != std::string::npos) column = static_cast<int>(i);
      }
      continue;
    }
    if (column >= static_cast<int>(row.size())) continue;
    const std::string& cell = row[column];
    static const std::regex code("`([^`]*)`");
    for (auto it = std::sregex_iterator(cell.begin(), cell.end(), code);
         it != std::sregex_iterator(); ++it) {
      std::string name = (*it)[1];
      name = name.substr(0, name.find(' '));  // "--size WxH", "--quantity NAME"
      names.insert(name);
    }
  }
  return names;
}

TEST(Glossary, NamesEveryLuaTableKey) {
  const std::set<std::string> keys = column_names("| Concept", "Lua key");
  ASSERT_GT(keys.size(), 30u) << "the glossary's table of concepts has no Lua key column";
  const std::vector<LuaTableKeys> tables = program_lua_table_keys();
  ASSERT_GE(tables.size(), 10u);
  for (const LuaTableKeys& table : tables) {
    for (const std::string& key : table.keys) {
      EXPECT_TRUE(keys.count(key))
          << table.function << "'s key `" << key << "` is not in docs/glossary.md";
    }
  }
}

TEST(Glossary, NamesEveryRenamedKeyWithItsNewName) {
  const std::set<std::string> old_names = column_names("| Old name", "Old name");
  const std::set<std::string> new_names = column_names("| Old name", "New name");
  for (const RenamedLuaKey& r : renamed_lua_keys()) {
    EXPECT_TRUE(old_names.count(r.old_key)) << "renamed key `" << r.old_key << "`";
    EXPECT_TRUE(new_names.count(r.new_key)) << "new key `" << r.new_key << "`";
  }
}

TEST(Glossary, NamesEveryCliFlag) {
  CLI::App app{"reconsim"};
  int status = 0;
  add_all_commands(app, status);
  const std::set<std::string> flags = column_names("| Concept", "CLI flag");
  const std::set<std::string> renamed = column_names("| Old name", "Old name");
  ASSERT_GT(flags.size(), 30u) << "the glossary's table of concepts has no CLI flag column";
  int checked = 0;
  for (const CLI::App* command : app.get_subcommands({})) {
    for (const CLI::Option* option : command->get_options()) {
      // A hidden option is a renamed one (RenamedOptions.h): the renamed table has it.
      const bool hidden = option->get_group().empty();
      for (const std::string& name : option->get_lnames()) {
        if (name == "help") continue;
        const std::string flag = "--" + name;
        EXPECT_TRUE((hidden ? renamed : flags).count(flag))
            << command->get_name() << " " << flag << " is not in docs/glossary.md"
            << (hidden ? "'s table of renamed names" : "");
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 60);
}

}  // namespace
}  // namespace reconsim
