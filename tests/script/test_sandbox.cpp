// The Lua sandbox: what scripts may not do is refused or stopped with a clear
// message, and the runner survives it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/TestPaths.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

class Sandbox : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_sandbox");
    fs::create_directories(dir_ / "scripts");
    options_.output_dir = (dir_ / "out").string();
    options_.default_model = test::shipped_model_dir();
    options_.read_dirs = {test::shipped_model_dir()};
    options_.timeout_seconds = 2.0;
    options_.max_memory_bytes = 64u << 20;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `code` as the script scripts/NAME.lua.
  ScriptResult run(const std::string& code, const std::string& name = "script") {
    const fs::path path = dir_ / "scripts" / (name + ".lua");
    std::ofstream(path) << code;
    return ScriptRunner(options_).run_file(path.string());
  }

  void expect_refused(const std::string& code, const std::string& message) {
    const ScriptResult r = run(code);
    EXPECT_FALSE(r.ok) << code;
    EXPECT_NE(r.error.find(message), std::string::npos) << code << "\n" << r.error;
  }

  fs::path dir_;
  ScriptOptions options_;
};

TEST_F(Sandbox, DangerousFunctionsAreAbsent) {
  expect_refused("os.execute('true')", "attempt to call a nil value (field 'execute')");
  expect_refused("io.popen('ls')", "attempt to call a nil value (field 'popen')");
  expect_refused("package.loadlib('x', 'y')", "attempt to index a nil value (global 'package')");
  expect_refused("dofile('/etc/passwd')", "reading /etc/passwd is not allowed");
  expect_refused("os.exit(3)", "attempt to call a nil value (field 'exit')");
  expect_refused("os.remove('x')", "attempt to call a nil value (field 'remove')");
}

TEST_F(Sandbox, BytecodeIsNotLoaded) {
  // A precompiled chunk starts with ESC 'Lua'; load() accepts only text.
  const ScriptResult r =
      run("local f, err = load('\\27Lua\\84\\0', 'x')\nassert(f == nil)\nerror(err)");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("attempt to load a binary chunk"), std::string::npos) << r.error;
  std::ofstream(dir_ / "scripts" / "compiled.lua", std::ios::binary) << "\x1bLua\x54";
  const ScriptResult file = ScriptRunner(options_).run_file((dir_ / "scripts/compiled.lua").string());
  EXPECT_FALSE(file.ok);
  EXPECT_NE(file.error.find("binary chunk"), std::string::npos) << file.error;
}

TEST_F(Sandbox, FilesAreReadOnlyBesideTheScriptAndWrittenOnlyUnderTheOutputFolder) {
  expect_refused("io.open('/etc/passwd')", "reading /etc/passwd is not allowed");
  expect_refused("io.lines('/etc/passwd')", "reading /etc/passwd is not allowed");
  expect_refused("io.open('" + (dir_ / "elsewhere.txt").string() + "', 'w')",
                 "is not allowed: scripts write only below");
  expect_refused("reconsim.write_csv('/tmp/x.csv', {x = {1}})", "is not allowed");
  expect_refused("io.open('" + options_.output_dir + "/../escape.txt', 'w')", "is not allowed");
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere.txt"));
  EXPECT_FALSE(fs::exists(dir_ / "escape.txt"));
  // Allowed: beside the script, and under the output folder.
  std::ofstream(dir_ / "scripts" / "data.txt") << "42\n";
  const ScriptResult ok = run(
      "local f = assert(io.open('" + (dir_ / "scripts/data.txt").string() + "'))\n"
      "assert(f:read('n') == 42)\n"
      "local g = assert(io.open('" + options_.output_dir + "/sub/result.txt', 'w'))\n"
      "g:write('done') g:close()\n");
  EXPECT_TRUE(ok.ok) << ok.error;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "sub" / "result.txt"));
}

TEST_F(Sandbox, RunawayScriptsAreStopped) {
  options_.timeout_seconds = 0.3;
  expect_refused("while true do end", "ran longer than its time limit of 0.3 s");
  options_.timeout_seconds = 20;
  expect_refused("local s = 'x' while true do s = s .. s end", "not enough memory");
  expect_refused("local t = {} for i = 1, 1e9 do t[i] = {i} end", "not enough memory");
  {
    // A terabyte string: Lua either refuses the size or runs out of the limit.
    const ScriptResult huge = run("local s = string.rep('x', 1 << 40)");
    EXPECT_FALSE(huge.ok);
    EXPECT_TRUE(huge.error.find("not enough memory") != std::string::npos ||
                huge.error.find("resulting string too large") != std::string::npos)
        << huge.error;
  }
  expect_refused("local function f(n) return 1 + f(n + 1) end f(1)", "stack overflow");
}

TEST_F(Sandbox, RequireFindsOnlyOurModuleAndFilesBesideTheScript) {
  std::ofstream(dir_ / "scripts" / "helper.lua") << "return {answer = 42}\n";
  const ScriptResult ok = run(
      "local h = require('helper')\nassert(h.answer == 42)\n"
      "assert(require('reconsim') == reconsim)\nassert(require('helper') == h)\n");
  EXPECT_TRUE(ok.ok) << ok.error;
  expect_refused("require('socket')", "module 'socket' not found");
  expect_refused("require('../escape')", "module '../escape' not found");
}

TEST_F(Sandbox, ErrorsNameTheScriptAndLineWithATraceback) {
  const ScriptResult r = run("local x = 1\nlocal function f()\n  error('boom')\nend\nf()\n", "bad");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("bad.lua:3: boom"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("stack traceback"), std::string::npos) << r.error;
  const ScriptResult syntax = run("local = 1\n", "syntax");
  EXPECT_FALSE(syntax.ok);
  EXPECT_NE(syntax.error.find("syntax.lua:1:"), std::string::npos) << syntax.error;
}

TEST_F(Sandbox, ScriptArgumentsArriveInArg) {
  options_.arguments = {"first", "2"};
  const ScriptResult r = run("assert(arg[1] == 'first' and arg[2] == '2' and #arg == 2)");
  EXPECT_TRUE(r.ok) << r.error;
}

}  // namespace
}  // namespace reconsim
