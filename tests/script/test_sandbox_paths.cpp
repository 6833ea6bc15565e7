// The sandbox's one gate for files: every way a script names a
// file (require, dofile, loadfile, io.open, io.lines, model loading, the writers)
// resolves the path the way the kernel will, symlinks included, and opens nothing
// outside the allowed folders. Relative writes land in the output folder and
// relative reads start beside the script.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "common/TestPaths.h"
#include "reconsim/script/ScriptRunner.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

using test::file_bytes;

// A test folder with the places a script may and may not reach:
//   scripts/      the script's folder (reads), with scripts/a/b.lua and data.txt
//   out/          the output folder (reads and writes)
//   honey/        outside: secret.txt ("HONEY") and secret.lua (sets ESCAPED)
//   secret.lua    outside, beside scripts/
// and symlinks that lead out: scripts/link_out and out/link_out -> honey/,
// out/dangling -> honey/made_by_dangling.txt (a file a write would create),
// out/loop -> out/loop.
class SandboxPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_paths");
    for (const char* folder : {"scripts/a", "out", "honey"}) fs::create_directories(dir_ / folder);
    std::ofstream(dir_ / "scripts/a/b.lua") << "return {inside = true}\n";
    std::ofstream(dir_ / "scripts/data.txt") << "42\n";
    std::ofstream(dir_ / "honey/secret.txt") << "HONEY\n";
    std::ofstream(dir_ / "honey/secret.lua") << "ESCAPED = true\nreturn 'HONEY'\n";
    std::ofstream(dir_ / "secret.lua") << "ESCAPED = true\nreturn 'HONEY'\n";
    std::ofstream(dir_ / "secret.txt") << "HONEY\n";
    fs::create_directory_symlink("../honey", dir_ / "scripts/link_out");
    fs::create_directory_symlink("../honey", dir_ / "out/link_out");
    fs::create_symlink("../honey/made_by_dangling.txt", dir_ / "out/dangling");
    fs::create_symlink("loop", dir_ / "out/loop");
    options_.output_dir = (dir_ / "out").string();
    options_.default_model = test::shipped_model_dir();
    options_.timeout_seconds = 30;
    options_.max_memory_bytes = 256u << 20;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_script(const std::string& code) {
    const fs::path path = dir_ / "scripts/script.lua";
    std::ofstream(path) << code;
    return path;
  }
  ScriptResult run(const std::string& code) {
    return ScriptRunner(options_).run_file(write_script(code).string());
  }
  void expect_refused(const std::string& code, const std::string& message) {
    const ScriptResult r = run(code);
    EXPECT_FALSE(r.ok) << code;
    EXPECT_NE(r.error.find(message), std::string::npos) << code << "\n" << r.error;
    EXPECT_EQ(r.error.find("HONEY"), std::string::npos) << code << "\n" << r.error;
  }
  // Every file outside out/ with its bytes (symlinks as their targets).
  std::map<std::string, std::string> outside_out() const {
    std::map<std::string, std::string> files;
    for (auto it = fs::recursive_directory_iterator(dir_); it != fs::recursive_directory_iterator();
         ++it) {
      const fs::path relative = fs::relative(it->path(), dir_);
      if (*relative.begin() == "out") {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_symlink()) {
        files[relative.string()] = "-> " + fs::read_symlink(it->path()).string();
        it.disable_recursion_pending();
      } else if (it->is_regular_file()) {
        files[relative.string()] = file_bytes(it->path());
      } else {
        files[relative.string()] = "(folder)";
      }
    }
    return files;
  }
  // The test folder as a module name from the root, e.g. ".tmp.reconsim_paths_1_X".
  std::string dir_as_module() const {
    std::string name;
    for (const fs::path& part : dir_.relative_path()) name += "." + part.string();
    return name;
  }

  fs::path dir_;
  ScriptOptions options_;
};

TEST_F(SandboxPaths, ModuleNamesThatAreNotPlainDottedWordsAreRefused) {
  // The old escape: a leading dot made "/tmp/.../secret.lua" of the name.
  const std::string absolute = dir_as_module() + ".secret";
  ASSERT_TRUE(fs::exists(dir_ / "secret.lua"));
  for (const std::string& name : std::vector<std::string>{absolute, absolute.substr(1) + ".", "a..b", ".a.b", "a.b.", "a/b", "/a/b", "a\\\\b",
        "..secret", "...", ".", "", "link_out.secret", "a.b\\0", "a. b"}) {
    const ScriptResult r = run("require(" + lua_quoted(name) + ")\n");
    EXPECT_FALSE(r.ok) << name;
    EXPECT_NE(r.error.find("not found"), std::string::npos) << name << "\n" << r.error;
  }
  EXPECT_EQ(run("assert(require('a.b').inside)\nassert(ESCAPED == nil)").error, "");
}

TEST_F(SandboxPaths, AbsolutePathsOutsideTheFoldersAreRefusedByEveryFunction) {
  const std::string secret = (dir_ / "honey/secret.txt").string();
  const std::string lua = (dir_ / "honey/secret.lua").string();
  const std::string q = lua_quoted(secret);
  expect_refused("io.open(" + q + ")", "reading " + secret + " is not allowed");
  expect_refused("io.lines(" + q + ")", "is not allowed");
  expect_refused("dofile(" + lua_quoted(lua) + ")", "is not allowed");
  expect_refused("loadfile(" + lua_quoted(lua) + ")", "is not allowed");
  expect_refused("reconsim.load(" + q + ")", "is not allowed");
  expect_refused("reconsim.write_csv(" + lua_quoted((dir_ / "x.csv").string()) + ", {x = {1}})",
                 "writing");
  expect_refused("reconsim.write_json('/x.json', {})", "writing /x.json is not allowed");
  expect_refused("reconsim.load_default():save(" + lua_quoted(dir_.string()) + ")",
                 "is not allowed");
  expect_refused("reconsim.load_default():save_procedure('/p.lua')", "is not allowed");
  // The message names the allowed folders and the flags that change them.
  const ScriptResult read = run("io.open(" + q + ")");
  EXPECT_NE(read.error.find("--read DIR"), std::string::npos) << read.error;
  EXPECT_NE(read.error.find((dir_ / "scripts").string()), std::string::npos) << read.error;
  const ScriptResult write = run("io.open(" + q + ", 'w')");
  EXPECT_NE(write.error.find("--out DIR"), std::string::npos) << write.error;
  EXPECT_EQ(file_bytes(dir_ / "honey/secret.txt"), "HONEY\n");
  EXPECT_FALSE(fs::exists(dir_ / "x.csv"));
}

TEST_F(SandboxPaths, DotDotThatEscapesOnlyAfterNormalizationIsRefused) {
  expect_refused("io.open('a/../../secret.txt')", "is not allowed");
  expect_refused("io.open('a/./../.././secret.txt')", "is not allowed");
  expect_refused("io.open('new/deeper/../../../secret.txt', 'w')", "is not allowed");
  expect_refused("io.open(reconsim.output_folder() .. '/x/../../secret.txt', 'a')",
                 "is not allowed");
  EXPECT_EQ(file_bytes(dir_ / "secret.txt"), "HONEY\n");
  // What stays inside is allowed, and is where the script meant.
  EXPECT_EQ(run("assert(io.open('a/../data.txt')):close()\n"
                "assert(io.open('x/../kept.txt', 'w')):close()")
                .error,
            "");
  EXPECT_TRUE(fs::exists(dir_ / "out/kept.txt"));
}

TEST_F(SandboxPaths, SymlinksThatLeadOutAreRefusedDanglingOnesToo) {
  expect_refused("io.open('link_out/secret.txt')", "it leads to " +
                                                       (dir_ / "honey/secret.txt").string());
  expect_refused("io.open('link_out/new.txt', 'w')", "is not allowed");
  expect_refused("io.open('dangling', 'w')", "is not allowed");
  expect_refused("reconsim.write_csv('dangling', {x = {1}})", "is not allowed");
  expect_refused("reconsim.write_json('link_out/r.json', {})", "is not allowed");
  expect_refused("dofile('link_out/secret.lua')", "is not allowed");
  expect_refused("io.open('loop', 'w')", "too many levels of symbolic links");
  EXPECT_FALSE(fs::exists(dir_ / "honey/made_by_dangling.txt"));
  EXPECT_FALSE(fs::exists(dir_ / "honey/new.txt"));
}

TEST_F(SandboxPaths, NulBytesAndOverlongNamesAreRefused) {
  expect_refused("io.open('data.txt\\0/../../secret.txt')", "NUL byte");
  expect_refused("io.open('x\\0', 'w')", "NUL byte");
  expect_refused("reconsim.write_csv('r.csv\\0.txt', {x = {1}})", "NUL byte");
  expect_refused("dofile('a/b.lua\\0')", "NUL byte");
  expect_refused("io.open(string.rep('n', 300), 'w')", "longer than");
  expect_refused("io.open(string.rep('n/', 3000))", "longer than");
  expect_refused("io.open('')", "empty");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "honey"), fs::directory_iterator()), 2)
      << "a file appeared outside out/";
}

TEST_F(SandboxPaths, RelativeWritesLandInTheOutputFolderAndReadsBesideTheScript) {
  const ScriptResult r = run(
      "reconsim.write_csv('r/curve.csv', {x = {1, 2}})\n"
      "reconsim.write_json('summary.json', {a = 1})\n"
      "local f = assert(io.open('note.txt', 'w')) f:write('n') f:close()\n"
      "assert(io.open('data.txt')):read('n')\n"  // beside the script
      "for line in io.lines('data.txt') do assert(line == '42') end\n"
      "assert(loadfile('a/b.lua'))().inside = true\n"
      "assert(dofile('a/b.lua').inside)\n"
      "print(reconsim.output_folder())\n"
      "assert(reconsim.output_folder() == " +
      lua_quoted((dir_ / "out").string()) + ")\n");
  EXPECT_TRUE(r.ok) << r.error;
  for (const char* file : {"r/curve.csv", "summary.json", "note.txt"}) {
    EXPECT_TRUE(fs::exists(dir_ / "out" / file)) << file;
  }
  EXPECT_FALSE(fs::exists(dir_ / "scripts/summary.json"));
  EXPECT_FALSE(fs::exists(fs::current_path() / "summary.json"));
}

// Thousands of random paths and module names, built from the pieces that have
// broken sandboxes (dots, slashes, backslashes, NULs, the symlinks, the folders'
// own names, absolute prefixes), given to every reading and writing function:
// nothing outside the allowed folders is ever read, written or loaded.
TEST_F(SandboxPaths, RandomPathsNeverReachAFileOutsideTheAllowedFolders) {
  std::mt19937 random(1990);
  const std::vector<std::string> pieces = {
      "..", ".", "", "a", "b", "b.lua", "secret", "secret.txt", "secret.lua", "honey", "scripts",
      "out", "link_out", "dangling", "loop", "data.txt", "\\", "..\\..", "~", std::string(1, '\0'),
      " ", "...", "//", dir_.filename().string(), "x.lua"};
  const auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(random); };
  std::string paths = "local paths = {\n";
  std::string modules = "local modules = {\n";
  for (int i = 0; i < 3000; ++i) {
    std::string path;
    switch (pick(4)) {
      case 0: path = dir_.string() + "/"; break;
      case 1: path = "/"; break;
      case 2: path = (dir_ / "out").string() + "/"; break;
      default: break;
    }
    const std::size_t parts = 1 + pick(6);
    for (std::size_t p = 0; p < parts; ++p) path += (p ? "/" : "") + pieces[pick(pieces.size())];
    paths += "  " + lua_quoted(path) + ",\n";
    std::string module;
    const std::size_t words = 1 + pick(5);
    for (std::size_t w = 0; w < words; ++w) {
      const std::string separators[] = {".", "..", "/", "\\", ""};
      module += (w ? separators[pick(5)] : (pick(4) == 0 ? "." : "")) + pieces[pick(pieces.size())];
    }
    if (pick(10) == 0) module = dir_as_module() + module;
    modules += "  " + lua_quoted(module) + ",\n";
  }
  paths += "}\n";
  modules += "}\n";
  const fs::path script = write_script(paths + modules + R"(
local opened, refused = 0, 0
local function check_text(text, how, p)
  if type(text) == 'string' and text:find('HONEY') then
    error('escaped: ' .. how .. ' ' .. (p:gsub('\0', '\\0')))
  end
end
for _, p in ipairs(paths) do
  local ok, f = pcall(io.open, p)
  if ok and f then
    opened = opened + 1
    local ok_read, text = pcall(f.read, f, 'a')
    if ok_read then check_text(text, 'io.open', p) end
    f:close()
  else
    refused = refused + 1
  end
  local ok_lines, lines = pcall(io.lines, p)
  if ok_lines then
    local ok_line, line = pcall(lines)
    if ok_line then check_text(line, 'io.lines', p) end
  end
  local ok_load, chunk = pcall(loadfile, p)
  if ok_load and chunk then pcall(chunk) end
  pcall(dofile, p)
  for _, mode in ipairs({'w', 'a', 'r+'}) do
    local ok_write, g = pcall(io.open, p, mode)
    if ok_write and g then g:write('written') g:close() end
  end
  pcall(reconsim.write_json, p, {x = 1})
  pcall(reconsim.write_csv, p, {x = {1}})
end
for _, name in ipairs(modules) do
  local ok, value = pcall(require, name)
  if ok then check_text(value, 'require', name) end
end
assert(ESCAPED == nil, 'a module outside the allowed folders ran')
assert(opened > 0 and refused > 0, 'the random paths should both open and be refused')
)");
  const std::map<std::string, std::string> before = outside_out();
  const ScriptResult r = ScriptRunner(options_).run_file(script.string());
  EXPECT_TRUE(r.ok) << r.error;
  const std::map<std::string, std::string> after = outside_out();
  for (const auto& [file, bytes] : after) {
    const auto was = before.find(file);
    EXPECT_TRUE(was != before.end() && was->second == bytes) << file << " changed outside out/";
  }
  EXPECT_EQ(after.size(), before.size());
  EXPECT_FALSE(fs::exists(dir_ / "honey/made_by_dangling.txt"));
}

TEST(ResolveLikeTheKernel, FollowsSymlinksInOrderAndDotDotAfterThem) {
  const fs::path dir = test::fresh_test_dir("reconsim_resolve");
  fs::create_directories(dir / "real/inner");
  fs::create_directory_symlink("real/inner", dir / "link");
  // link/.. is real/, not dir/: ".." applies to where the link leads.
  EXPECT_EQ(resolve_like_the_kernel("link/../x", dir.string()), (dir / "real/x").string());
  EXPECT_EQ(resolve_like_the_kernel((dir / "link").string(), "/nowhere"),
            (dir / "real/inner").string());
  EXPECT_EQ(resolve_like_the_kernel("a/./b/../c", dir.string()), (dir / "a/c").string());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reconsim
