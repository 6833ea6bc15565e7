// `reconsim` run as a user runs it: exit codes, stdout and stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/AppendixA.h"
#include "common/TestPaths.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_cli");
  }
  void TearDown() override { fs::remove_all(dir_); }

  CommandResult run(const std::string& arguments) {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string command = std::string("'") + RECONSIM_EXECUTABLE + "' " + arguments +
                                " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int raw = std::system(command.c_str());
    CommandResult result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.out = slurp(out);
    result.err = slurp(err);
    return result;
  }

  fs::path dir_;
};

TEST_F(Cli, InfoJsonOnTheDefaultModelReportsTheWholeModel) {
  const CommandResult r = run("info --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["segments"].size(), 7u);
  EXPECT_EQ(json["coordinates"].size(), 7u);
  EXPECT_EQ(json["joints"].size(), 6u);
  EXPECT_EQ(json["functions"].size(), 12u);
  ASSERT_EQ(json["muscles"].size(), 44u);
  const auto& knee = json["coordinates"][3];
  EXPECT_EQ(knee["name"], "knee_angle");
  EXPECT_EQ(knee["unit"], "deg");
  EXPECT_DOUBLE_EQ(knee["range"][0].template get<double>(), -90.0);
  EXPECT_DOUBLE_EQ(knee["range"][1].template get<double>(), 0.0);
  // Every muscle's four parameters equal Appendix A.
  for (std::size_t i = 0; i < std::size(test::kAppendixA); ++i) {
    const auto& expected = test::kAppendixA[i];
    const auto& m = json["muscles"][i];
    EXPECT_EQ(m["name"], expected.name);
    EXPECT_DOUBLE_EQ(m["max_force"].template get<double>(), expected.max_force) << expected.name;
    EXPECT_DOUBLE_EQ(m["optimal_fiber_length"].template get<double>(),
                     expected.optimal_fiber_length)
        << expected.name;
    EXPECT_DOUBLE_EQ(m["tendon_slack_length"].template get<double>(),
                     expected.tendon_slack_length)
        << expected.name;
    EXPECT_NEAR(m["pennation_angle_deg"].template get<double>(), expected.pennation_angle, 1e-12)
        << expected.name;
  }
  const auto& sol = json["muscles"][33];
  EXPECT_EQ(sol["name"], "SOL");
  EXPECT_DOUBLE_EQ(sol["max_force"].template get<double>(), 2839.0);
  EXPECT_DOUBLE_EQ(sol["optimal_fiber_length"].template get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(sol["tendon_slack_length"].template get<double>(), 0.268);
  EXPECT_NEAR(sol["pennation_angle_deg"].template get<double>(), 25.0, 1e-12);
  EXPECT_EQ(sol["groups"], nlohmann::json::array({"ankle_pf"}));
}

// A model's wrap objects and each muscle's wraps, in text and JSON.
TEST_F(Cli, InfoListsWrapObjectsAndMuscleWraps) {
  // The joint file names its muscle file.
  const std::string files = "'" + test::fixture_dir() + "/wraps/wraps.jnt'";
  const CommandResult text = run("info " + files);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("Wrap objects (17):"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("cylinder on femur, radius 0.025, length 0.08 m, quadrant -x; "
                          "wrapped by vasti"),
            std::string::npos)
      << text.out;
  const CommandResult r = run("info --json " + files);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["wrap_objects"].size(), 17u);
  nlohmann::json condyles;
  for (const auto& w : json["wrap_objects"]) {
    if (w["name"] == "condyles") condyles = w;
  }
  ASSERT_FALSE(condyles.is_null());
  EXPECT_EQ(condyles["shape"], "cylinder");
  EXPECT_EQ(condyles["segment"], "femur");
  EXPECT_DOUBLE_EQ(condyles["radius"].get<double>(), 0.025);
  EXPECT_DOUBLE_EQ(condyles["length"].get<double>(), 0.08);
  EXPECT_DOUBLE_EQ(condyles["xyz_body_rotation_deg"][1].get<double>(), 90.0);
  EXPECT_EQ(condyles["quadrant"], "-x");
  const auto& vasti = json["muscles"][0];
  ASSERT_EQ(vasti["name"], "vasti");
  ASSERT_EQ(vasti["wraps"].size(), 1u);
  EXPECT_EQ(vasti["wraps"][0]["object"], "condyles");
  EXPECT_EQ(vasti["wraps"][0]["range"], nlohmann::json::array({-1, -1}));
}

TEST_F(Cli, InfoPrintsText) {
  const CommandResult r = run("info");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Muscles (44)"), std::string::npos);
  EXPECT_NE(r.out.find("knee_angle"), std::string::npos);
}

TEST_F(Cli, EveryCommandHasHelp) {
  for (const char* command : {"", "info ", "check ", "convert ", "eval ", "sweep ", "run "}) {
    const CommandResult r = run(std::string(command) + "--help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << command << r.out;
  }
}

TEST_F(Cli, ErrorsPrintFileLineColumnAndExitNonZero) {
  const fs::path bad = dir_ / "bad.jnt";
  std::ofstream(bad) << "beginsegment pelvis\nendsegment\n\nbogus_keyword 1\n";
  const CommandResult r = run("check '" + bad.string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(bad.string() + ":4:1: error: unknown keyword 'bogus_keyword'"),
            std::string::npos)
      << r.err;
}

TEST_F(Cli, CheckAcceptsTheShippedAndTheFixtureFiles) {
  const CommandResult r = run("check '" + test::shipped_joint_file() + "' '" + test::shipped_muscle_file() +
                    "' '" + test::fixture_1990_joint_file() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("44 muscles"), std::string::npos) << r.out;
}

TEST_F(Cli, ConvertWritesTheLaterDialectAndRefusesToOverwrite) {
  const std::string out = (dir_ / "converted").string();
  const std::string args = "convert '" + test::fixture_1990_joint_file() + "' '" +
                           test::fixture_1990_muscle_file() + "' --out '" + out + "'";
  CommandResult r = run(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string written = out + "/lower_limb_1990.jnt";
  EXPECT_NE(slurp(written).find("begingencoord q4"), std::string::npos);
  const CommandResult info = run("info --json '" + written + "'");
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["dialect"], "simm");
  const std::string before = slurp(written);
  r = run(args);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("exists already"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(written), before);
}

TEST_F(Cli, UnknownCommandsAndMissingModelsFail) {
  EXPECT_NE(run("frobnicate").status, 0);
  const CommandResult r = run("info '" + (dir_ / "nothing.jnt").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nothing.jnt: error: no such file or folder"), std::string::npos) << r.err;
}


TEST_F(Cli, EvalJsonReportsEveryMuscleAtThePose) {
  const CommandResult r = run("eval --pose knee_angle=-30,ankle_angle=10 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(json["pose"]["knee_angle"].template get<double>(), -30.0);
  EXPECT_DOUBLE_EQ(json["pose"]["ankle_angle"].template get<double>(), 10.0);
  ASSERT_EQ(json["muscles"].size(), 44u);
  for (const auto& m : json["muscles"]) {
    // A moment is the tendon force times the moment arm, coordinate by coordinate.
    for (const auto& [coordinate, arm] : m["moment_arms"].items()) {
      EXPECT_NEAR(m["moments"][coordinate].template get<double>(),
                  arm.template get<double>() * m["tendon_force"].template get<double>(), 1e-9)
          << m["name"] << " " << coordinate;
    }
  }
  // The soleus spans the ankle but not the knee.
  const auto& sol = json["muscles"][33];
  EXPECT_EQ(sol["name"], "SOL");
  EXPECT_DOUBLE_EQ(sol["moment_arms"]["knee_angle"].template get<double>(), 0.0);
  EXPECT_LT(sol["moment_arms"]["ankle_angle"].template get<double>(), 0.0);  // plantarflexor
}

TEST_F(Cli, SweepCsvAgreesWithEval) {
  const CommandResult sweep =
      run("sweep --coordinate knee_angle --from -90 --to 0 --step 30 --muscles RF,VASINT --csv");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  std::istringstream lines(sweep.out);
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header, "knee_angle (deg),RF (N m),VASINT (N m)");
  std::vector<std::string> rows;
  while (std::getline(lines, row)) rows.push_back(row);
  ASSERT_EQ(rows.size(), 4u);  // -90, -60, -30, 0
  EXPECT_EQ(rows[2].substr(0, 4), "-30,");
  const double rf_at_minus_30 = std::stod(rows[2].substr(4, rows[2].find(',', 4) - 4));
  const CommandResult eval = run("eval --pose knee_angle=-30 --json");
  ASSERT_EQ(eval.status, 0) << eval.err;
  const auto json = nlohmann::json::parse(eval.out);
  EXPECT_NEAR(rf_at_minus_30, json["muscles"][27]["moments"]["knee_angle"].template get<double>(),
              1e-9);
}

TEST_F(Cli, SweepOfAGroupSumsItsMembersInItsDirection) {
  const CommandResult r =
      run("sweep --coordinate hip_flexion --from -10 --to 120 --step 10 --group hip_ext --sum");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "hip_flexion (deg)\thip_ext moment (N m)");
  // Extension is negative hip flexion: the summed extension moments are negative.
  std::istringstream lines(r.out);
  std::string row;
  std::getline(lines, row);
  int rows = 0;
  while (std::getline(lines, row)) {
    ++rows;
    EXPECT_LT(std::stod(row.substr(row.find('\t') + 1)), 0.0) << row;
  }
  EXPECT_EQ(rows, 14);
}

// A renamed flag works for one version, with a warning that names the new one.
TEST_F(Cli, RenamedFlagsStillWorkAndNameTheirNewSpelling) {
  const CommandResult now =
      run("sweep --coordinate knee_angle --from -90 --to 0 --step 45 --muscles RF "
          "--moment-coordinate hip_flexion --csv");
  ASSERT_EQ(now.status, 0) << now.err;
  EXPECT_EQ(now.err, "");
  const CommandResult old =
      run("sweep --coord knee_angle --from -90 --to 0 --step 45 --muscles RF "
          "--moment-coord hip_flexion --csv");
  ASSERT_EQ(old.status, 0) << old.err;
  EXPECT_EQ(old.out, now.out);
  EXPECT_NE(old.err.find("warning: --coord is now --coordinate"), std::string::npos) << old.err;
  EXPECT_NE(old.err.find("warning: --moment-coord is now --moment-coordinate"), std::string::npos)
      << old.err;
  // Both at once would name two coordinates.
  const CommandResult both = run(
      "sweep --coordinate knee_angle --coord ankle_angle --from -90 --to 0 --step 45 --muscles RF");
  EXPECT_NE(both.status, 0);
  EXPECT_NE(both.err.find("--coord is the old name of --coordinate: give --coordinate once"),
            std::string::npos)
      << both.err;
  // info's muscle file is --muscle-file, as in every other command: --muscles names
  // muscles, so there it is refused rather than read as a file.
  const CommandResult info = run("info --muscles lower_limb_1990.msl");
  EXPECT_NE(info.status, 0);
  EXPECT_NE(info.err.find("info's muscle file is now --muscle-file"), std::string::npos)
      << info.err;
  const CommandResult file = run("info '" + test::shipped_model_dir() +
                                 "/lower_limb_1990.jnt' --muscle-file '" +
                                 test::shipped_muscle_file() + "'");
  EXPECT_EQ(file.status, 0) << file.err;
  EXPECT_NE(file.out.find("SOL"), std::string::npos);
  // The renamed names are not advertised.
  const CommandResult help = run("sweep --help");
  EXPECT_NE(help.out.find("--coordinate"), std::string::npos);
  EXPECT_EQ(help.out.find("--coord "), std::string::npos) << help.out;
}

// A ratio has no unit: its column header has none, as in plots and rs.motion.
TEST_F(Cli, ARatioHasNoUnitInTheSweepHeader) {
  const CommandResult r = run("sweep --coordinate knee_angle --from -90 --to 0 --step 45 "
                              "--muscles RF --quantity normalized_fiber_length --csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "knee_angle (deg),RF") << r.out;
}

TEST_F(Cli, EvalAndSweepRejectBadArguments) {
  struct Case {
    const char* arguments;
    const char* message;
  };
  const Case cases[] = {
      {"eval --pose knee_angle=-130", "outside its range"},
      {"eval --pose kneeangle=-30", "unknown coordinate 'kneeangle'"},
      {"eval --pose knee_angle=abc", "not a finite number"},
      {"eval --pose knee_angle", "not NAME=VALUE"},
      {"sweep --coordinate knee_angle --from 0 --to -90 --step 1 --muscles RF", "backwards"},
      {"sweep --coordinate knee_angle --from -90 --to 0 --step 0 --muscles RF", "step"},
      {"sweep --coordinate knee_angle --from -90 --to 0 --step 1 --muscles XX", "unknown muscle 'XX'"},
      {"sweep --coordinate knee_angle --from -90 --to 0 --step 1 --group nope", "unknown muscle group"},
      {"sweep --coordinate knee_angle --from -90 --to 0 --step 1 --muscles RF --quantity speed",
       "unknown quantity 'speed'"},
      {"sweep --coordinate knee_angle --from -90 --to 0 --step 1", "--muscles or --group"},
      // A backward or empty range says which way the coordinate runs.
      {"sweep --coordinate knee_angle --from 0 --to -90 --step 1 --muscles RF",
       "sweep: the range from 0 deg to -90 deg runs backwards; give from < to: knee_angle runs "
       "from -90 deg (flexion: knee_bend) to 0 deg (extension: knee_ext)"},
      {"sweep --coordinate ankle_angle --from 10 --to 10 --step 1 --muscles SOL",
       "the range from 10 deg to 10 deg is empty"},
      {"sweep --from -90 --to 0 --step 1 --muscles RF", "needs --coordinate"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run(c.arguments);
    EXPECT_EQ(r.status, 1) << c.arguments;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << "\n" << r.err;
  }
}


// The procedure a script saves is a script of its own: `reconsim run` replays it on
// the model it was made on and saves the same model the session had.
TEST_F(Cli, ASavedProcedureReplaysWithReconsimRun) {
  const fs::path script = dir_ / "edit.lua";
  std::ofstream(script) << "local m = reconsim.load_default()\n"
                           "m:lengthen_tendon('SOL', 0.01)\n"
                           "m:transfer('TIBPOST', {segment = 'calcn', point = {0.1, 0.03, 0}})\n"
                           "m:muscle('RF').max_force = 900\n"
                           "m:save('direct')\n"
                           "m:save_procedure('procedure.lua')\n";
  CommandResult r = run("run '" + script.string() + "' --out '" + (dir_ / "out").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("run '" + (dir_ / "out/procedure.lua").string() + "' --out '" +
          (dir_ / "again").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err << slurp(dir_ / "out/procedure.lua");
  for (const char* file : {"model.jnt", "model.msl"}) {
    const std::string replayed = slurp(dir_ / "again" / file);
    EXPECT_FALSE(replayed.empty()) << file;
    EXPECT_EQ(replayed, slurp(dir_ / "out/direct" / file)) << file;
  }
}

TEST_F(Cli, RunExecutesAScriptAndReportsErrorsWithFileAndLine) {
  const fs::path script = dir_ / "ok.lua";
  std::ofstream(script) << "local m = reconsim.load_default()\n"
                           "m:lengthen_tendon('SOL', 0.01)\n"
                           "reconsim.write_json('r.json', {force = m:muscle('SOL'):force()})\n"
                           "m:save_procedure('procedure.lua')\n";
  const std::string out = (dir_ / "out").string();
  CommandResult r = run("run '" + script.string() + "' --out '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string first = slurp(dir_ / "out" / "r.json");
  EXPECT_NE(first.find("\"force\":"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "out" / "procedure.lua").find("m:lengthen_tendon(\"SOL\", 0.01)"),
            std::string::npos);
  r = run("run '" + script.string() + "' --out '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "out" / "r.json"), first);  // byte-identical on a second run

  const fs::path bad = dir_ / "bad.lua";
  std::ofstream(bad) << "local m = reconsim.load_default()\nm:muscle('NOPE')\n";
  r = run("run '" + bad.string() + "' --out '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.lua:2: unknown muscle 'NOPE'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stack traceback"), std::string::npos) << r.err;

  std::ofstream(dir_ / "loop.lua") << "while true do end\n";
  r = run("run '" + (dir_ / "loop.lua").string() + "' --timeout 0.2");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("time limit of 0.2 s"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace reconsim
