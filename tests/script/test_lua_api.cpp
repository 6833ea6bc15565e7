// The reconsim Lua API against the engine's own numbers, and its errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

class LuaApi : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_lua_api");
    options_.output_dir = (dir_ / "out").string();
    options_.default_model = test::shipped_model_dir();
    options_.read_dirs = {test::shipped_model_dir()};
  }
  void TearDown() override { fs::remove_all(dir_); }

  ScriptResult run(const std::string& code) {
    const fs::path path = dir_ / "api.lua";
    std::ofstream(path) << code;
    return ScriptRunner(options_).run_file(path.string());
  }
  void expect_ok(const std::string& code) {
    const ScriptResult r = run(code);
    EXPECT_TRUE(r.ok) << r.error;
  }
  void expect_error(const std::string& code, const std::string& message) {
    const ScriptResult r = run(code);
    EXPECT_FALSE(r.ok) << code;
    EXPECT_NE(r.error.find(message), std::string::npos) << code << "\n" << r.error;
    EXPECT_NE(r.error.find("api.lua:"), std::string::npos) << r.error;
  }
  std::string read(const std::string& name) {
    std::ifstream in(dir_ / "out" / name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  fs::path dir_;
  ScriptOptions options_;
};

// The engine's value at a pose, for comparison with what scripts see.
double engine_force(const char* muscle, double knee_deg, double ankle_deg) {
  const Model model = load_model(test::shipped_model_dir()).model;
  State state(model);
  state.q[model.find_coordinate("knee_angle")] = degrees_to_radians(knee_deg);
  state.q[model.find_coordinate("ankle_angle")] = degrees_to_radians(ankle_deg);
  evaluate_pose(model, state);
  return state.muscles[model.find_muscle(muscle)].tendon_force;
}

TEST_F(LuaApi, ModelsMusclesAndPoses) {
  const double expected = engine_force("MEDGAS", -30, 10);
  std::ostringstream code;
  code.precision(17);
  code << "local rs = require('reconsim')\n"
          "assert(rs == reconsim and type(rs.api_version) == 'string')\n"
          "local m = rs.load_default()\n"
          "m:set('knee_angle', -30)\n"
          "m:set{ankle_angle = 10}\n"
          "assert(m:get('knee_angle') == -30 and m:get('ankle_angle') == 10)\n"
          "local g = m:muscle('MEDGAS')\n"
          "assert(g.name == 'MEDGAS' and g.max_force == 1113)\n"
          "assert(math.abs(g:force() - " << expected << ") < 1e-9)\n"
          "assert(g:length() > 0.3 and g:fiber_length() > 0)\n"
          "assert(math.abs(g:force() - g:active_force() - g:passive_force()) < 1e-9)\n"
          "assert(g:moment_arm('ankle_angle') < 0 and g:moment_arm('knee_angle') ~= 0)\n"
          "assert(math.abs(g:moment('ankle_angle') - g:force() * g:moment_arm('ankle_angle')) < 1e-9)\n"
          "assert(math.abs(g.pennation_angle - 17) < 1e-12)\n"
          "assert(#m:muscles() == 44 and #m:coordinates() == 7 and #m:groups() == 12)\n"
          "assert(m:group('knee_ext')[1] == 'RF')\n"
          "local pf = m:moment('ankle_angle', 'ankle_pf')\n"
          "local three = m:moment('ankle_angle', {'SOL', 'MEDGAS', 'LATGAS'})\n"
          "assert(pf < three and three < 0)\n";
  expect_ok(code.str());
}

TEST_F(LuaApi, SettingAParameterChangesTheForce) {
  expect_ok(
      "local m = reconsim.load_default()\n"
      "local sol = m:muscle('SOL')\n"
      "local before = sol:force()\n"
      "sol.tendon_slack_length = sol.tendon_slack_length + 0.01\n"
      "assert(math.abs(sol.tendon_slack_length - 0.278) < 1e-15)\n"
      "assert(sol:force() < before)\n"
      "sol.activation = 0.5\n"
      "sol.pennation_angle = 20\n"
      "assert(math.abs(sol.pennation_angle - 20) < 1e-12)\n");
}

TEST_F(LuaApi, SweepsAndResultFilesAreDeterministic) {
  const std::string code =
      "local m = reconsim.load_default()\n"
      "local t = m:sweep{coordinate = 'ankle_angle', from = -40, to = 30, step = 10,\n"
      "                  quantity = 'moment', muscles = {'SOL', 'MEDGAS'}}\n"
      "assert(#t.x == 8 and t.x[2] == -30 and t.x[8] == 30)\n"
      "for i = 1, #t.x do\n"
      "  assert(math.abs(t.y[i] - t.curves.SOL[i] - t.curves.MEDGAS[i]) < 1e-9)\n"
      "end\n"
      "local g = m:sweep{coordinate = 'knee_angle', from = -90, to = 0, step = 45, group = 'knee_ext'}\n"
      "assert(#g.x == 3 and g.y[2] > 0)\n"
      "reconsim.write_csv('" + options_.output_dir + "/t.csv', t)\n"
      "reconsim.write_json('" + options_.output_dir + "/t.json', {sweep = t, note = 'pf'})\n"
      "m:save('" + options_.output_dir + "/model')\n";
  expect_ok(code);
  const std::string csv = read("t.csv");
  const std::string json = read("t.json");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "x,y,MEDGAS,SOL");
  EXPECT_NE(json.find("\"note\":\"pf\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "model" / "model.jnt"));
  expect_ok(code);
  EXPECT_EQ(read("t.csv"), csv);
  EXPECT_EQ(read("t.json"), json);
  // The saved model reads back.
  EXPECT_EQ(load_model((dir_ / "out" / "model").string()).model.muscles.size(), 44u);
}

TEST_F(LuaApi, BadArgumentsGiveClearErrors) {
  const std::string m = "local m = reconsim.load_default()\n";
  expect_error(m + "m:muscle('NOPE')", "unknown muscle 'NOPE'");
  expect_error(m + "m:set('kneeangle', 1)", "unknown coordinate 'kneeangle'");
  expect_error(m + "m:get('x')", "unknown coordinate 'x'");
  expect_error(m + "m:set('knee_angle', 30)", "knee_angle = 30 is outside its range [-90, 0]");
  expect_error(m + "m:set('knee_angle', 'abc')", "number expected");
  expect_error(m + "m:muscle('SOL').tendon_slack_length = -1", "tendon_slack_length must be positive");
  expect_error(m + "m:muscle('SOL').activation = 2", "activation must be in [0, 1]");
  expect_error(m + "m:muscle('SOL').pennation_angle = 95", "pennation_angle must be in [0, 90) degrees");
  expect_error(m + "m:muscle('SOL').max_force = 'strong'", "max_force must be a number");
  expect_error(m + "m:muscle('SOL').color = 1", "cannot be set");
  expect_error(m + "local x = m:muscle('SOL').colour", "no field or method 'colour'");
  expect_error(m + "m:moment('ankle_angle', 'nogroup')", "unknown muscle group 'nogroup'");
  expect_error(m + "m:moment('ankle_angle', {'SOL', 3})", "muscles[2] must be a name");
  expect_error(m + "m:sweep{coordinate = 'ankle_angle', from = 0, to = -10, step = 1, muscles = {'SOL'}}",
               "backwards");
  expect_error(m + "m:sweep{coordinate = 'ankle_angle', from = 0, to = 10, muscles = {'SOL'}}",
               "needs a number 'step'");
  expect_error(m + "m:sweep{coordinate = 'ankle_angle', from = 0, to = 10, step = 1, muscles = {'SOL'}, quantity = 'speed'}",
               "unknown quantity 'speed'");
  expect_error(m + "m.set(42, 'knee_angle', 1)", "call it as m:set(...), with ':'");
  expect_error(m + "m.lengthen_tendon('SOL', 0.01)",
               "Model:lengthen_tendon is a method: call it as m:lengthen_tendon(...)");
  expect_error(m + "m:sweep{corod = 'knee_angle', from = -90, to = 0, step = 1, muscles = {'RF'}}",
               "unknown key 'corod' (did you mean 'coordinate'?)");
  expect_error(m + "assert(getmetatable(m) == 'locked') setmetatable(m, {})", "table expected");
  expect_error("reconsim.load('/etc/passwd')", "reading /etc/passwd is not allowed");
  expect_error("reconsim.write_csv('" + options_.output_dir + "/x.csv', {})", "needs a table with x");
}

}  // namespace
}  // namespace reconsim
