// Libraries of Lua functions that layers above core/script give one runner
// (LuaLibrary.h, ScriptOptions::libraries): their functions are there for that runner
// only, their table keys are checked while they are open, rs.motion draws its plot file
// through the library that draws plots, and a script without a library is told which
// one it lacks.
#include <gtest/gtest.h>
#include <lua.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "common/TestPaths.h"
#include "reconsim/plot/PlotData.h"
#include "reconsim/script/LuaExtensions.h"
#include "reconsim/script/LuaLibrary.h"
#include "reconsim/script/LuaTableKeys.h"
#include "reconsim/script/ScriptRunner.h"
#ifdef RECONSIM_HAVE_RENDER
#include "reconsim/render/lua/LuaRenderLibrary.h"
#endif

namespace reconsim {
namespace {

namespace fs = std::filesystem;

int hello_calls = 0;

// rs.hello{name = "..."}: counts its calls and returns nothing.
int hello(lua_State* L) {
  check_lua_table_keys(L, 1, "rs.hello");
  ++hello_calls;
  return 0;
}

LuaLibrary hello_library() {
  LuaLibrary library;
  library.functions = {{"hello", protect_lua_call<hello>}};
  library.table_keys = {{"rs.hello", {"name"}}};
  return library;
}

// A plot drawer that only records what it was asked to draw.
struct DrawnPlot {
  int checked = 0;
  std::string path;
  std::optional<int> width, height;
  std::size_t curves = 0;
};
DrawnPlot drawn;
const LuaPlotFileWriter kRecordingWriter = {[](const LuaPlotFile&) { ++drawn.checked; },
                                            [](const PlotData& data, const LuaPlotFile& file) {
                                              drawn.path = file.path;
                                              drawn.width = file.width;
                                              drawn.height = file.height;
                                              drawn.curves = data.curves.size();
                                            }};

class LuaLibraries : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_lua_libraries");
    options_.output_dir = (dir_ / "out").string();
    options_.default_model = test::shipped_model_dir();
    options_.read_dirs = {test::shipped_model_dir()};
    // Two frames of the knee, as a motion of the model's own coordinate names.
    std::ofstream(dir_ / "knee.mot") << "knee\nversion=1\nnRows=2\nnColumns=2\ninDegrees=yes\n"
                                        "endheader\ntime\tknee_angle\n0\t-10\n0.01\t-20\n";
    hello_calls = 0;
    drawn = DrawnPlot{};
  }
  void TearDown() override { fs::remove_all(dir_); }

  ScriptResult run(const std::string& code) {
    const fs::path path = dir_ / "libraries.lua";
    std::ofstream(path) << "local rs = require('reconsim')\n" << code;
    return ScriptRunner(options_).run_file(path.string());
  }

  fs::path dir_;
  ScriptOptions options_;
};

TEST_F(LuaLibraries, WithoutThePictureLibraryItsFunctionsAreNilAndACallNamesIt) {
  const ScriptResult nil =
      run("assert(rs.render == nil and rs.animate == nil and rs.plot == nil)\n"
          "assert(type(rs.motion) == 'function' and type(rs.plot_data) == 'function')\n");
  EXPECT_TRUE(nil.ok) << nil.error;

  const ScriptResult call = run("rs.render{file = 'a.png'}\n");
  ASSERT_FALSE(call.ok);
  EXPECT_NE(call.error.find("libraries.lua:2: attempt to call a nil value (field 'render'): "
                            "reconsim.render is in the picture library (core/render/lua), which "
                            "this program did not open for its scripts"),
            std::string::npos)
      << call.error;
  // Any other nil call keeps Lua's own message.
  const ScriptResult other = run("rs.rendr{}\n");
  ASSERT_FALSE(other.ok);
  EXPECT_NE(other.error.find("(field 'rendr')\n"), std::string::npos) << other.error;
}

TEST_F(LuaLibraries, ALibrarysFunctionsAreThereForItsRunnerOnly) {
  options_.libraries.push_back(hello_library());
  const ScriptResult with = run("rs.hello{name = 'a'}\nrs.hello{}\n");
  EXPECT_TRUE(with.ok) << with.error;
  EXPECT_EQ(hello_calls, 2);

  options_.libraries.clear();
  const ScriptResult without = run("assert(rs.hello == nil)\n");
  EXPECT_TRUE(without.ok) << without.error;
  EXPECT_EQ(hello_calls, 2);
}

TEST_F(LuaLibraries, ALibrarysTableKeysAreCheckedWhileItIsOpen) {
  options_.libraries.push_back(hello_library());
  const ScriptResult typo = run("rs.hello{nmae = 'a'}\n");
  ASSERT_FALSE(typo.ok);
  EXPECT_NE(typo.error.find("rs.hello: unknown key 'nmae' (did you mean 'name'?); it takes name"),
            std::string::npos)
      << typo.error;
  EXPECT_EQ(hello_calls, 0);
  // The core's declarations do not know the library's function.
  for (const LuaTableKeys& table : lua_table_keys()) EXPECT_NE(table.function, "rs.hello");
}

TEST_F(LuaLibraries, RsMotionDrawsItsPlotThroughTheLibraryThatDrawsPlots) {
  const std::string call = "rs.motion{model = rs.load_default(), file = '" +
                           (dir_ / "knee.mot").string() +
                           "', muscles = {'SOL', 'VASINT'}, plot = 'knee.svg', width = 300}\n";
  const ScriptResult without = run(call);
  ASSERT_FALSE(without.ok);
  EXPECT_NE(without.error.find("rs.motion: plot = needs the picture library (core/render/lua)"),
            std::string::npos)
      << without.error;

  LuaLibrary drawing;
  drawing.plot_files = &kRecordingWriter;
  options_.libraries.push_back(drawing);
  const ScriptResult with = run(call);
  ASSERT_TRUE(with.ok) << with.error;
  EXPECT_EQ(drawn.checked, 1);
  EXPECT_EQ(fs::path(drawn.path), fs::weakly_canonical(dir_ / "out" / "knee.svg"));
  EXPECT_EQ(drawn.width, 300);
  EXPECT_FALSE(drawn.height.has_value());  // the drawer's default
  EXPECT_EQ(drawn.curves, 2u);
}

#ifdef RECONSIM_HAVE_RENDER
TEST_F(LuaLibraries, ThePictureLibraryAddsRenderAnimateAndPlot) {
  options_.libraries.push_back(render::picture_lua_library());
  const ScriptResult r =
      run("assert(type(rs.render) == 'function' and type(rs.animate) == 'function')\n"
          "assert(type(rs.plot) == 'function')\n");
  EXPECT_TRUE(r.ok) << r.error;
}
#endif

}  // namespace
}  // namespace reconsim
