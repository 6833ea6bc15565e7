// What `reconsim` tells the user: an error printed once,
// "did you mean" for a misspelt name, a warning for an implausible amount (with
// the likely unit), and CSV names quoted so that they read back as one column.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/TestPaths.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++n;
  }
  return n;
}

class Messages : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_dir("reconsim_messages"); }
  void TearDown() override { fs::remove_all(dir_); }

  Outcome run(const std::string& arguments) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = std::string("'") + RECONSIM_EXECUTABLE + "' " + arguments +
                                " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int raw = std::system(command.c_str());
    Outcome o;
    o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.out = slurp(out);
    o.err = slurp(err);
    return o;
  }

  // Runs a script (its text) with its output folder `out`, which it also gets as
  // the absolute string OUT (substituted), so it writes there however relative
  // paths resolve.
  Outcome run_script(std::string text) {
    const fs::path out = dir_ / "out";
    fs::create_directories(out);
    for (std::size_t at = text.find("OUT"); at != std::string::npos; at = text.find("OUT")) {
      text.replace(at, 3, out.string());
    }
    std::ofstream(dir_ / "script.lua") << text;
    return run("run '" + (dir_ / "script.lua").string() + "' --out '" + out.string() + "'");
  }

  fs::path dir_;
};

TEST_F(Messages, AWriteErrorIsPrintedOnce) {
  const std::string target = (dir_ / "missing" / "out.png").string();
  const Outcome r = run("render --out '" + target + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(count(r.err, "error:"), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("reconsim: error: " + target + ": the folder", 0), 0u) << r.err;
  EXPECT_EQ(count(r.err, "\n"), 1u) << "one line: " << r.err;
}

TEST_F(Messages, AReaderErrorIsPrintedOnceToo) {
  std::ofstream(dir_ / "bad.jnt") << "name test\nbogus_keyword\n";
  const Outcome r = run("info '" + (dir_ / "bad.jnt").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(count(r.err, "error:"), 1u) << r.err;
}

TEST_F(Messages, AMisspeltNameGetsASuggestion) {
  Outcome r = run("eval --pose kneeangle=10");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unknown coordinate 'kneeangle' (did you mean 'knee_angle'?)"),
            std::string::npos)
      << r.err;
  r = run_script("local m = reconsim.load_default()\nm:lengthen_tendon('soleus', 0.01)\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unknown muscle 'soleus' (did you mean 'SOL'?)"), std::string::npos)
      << r.err;
  r = run_script("local m = reconsim.load_default()\nm:muscle('sol')\n");
  EXPECT_NE(r.err.find("unknown muscle 'sol' (names are case-sensitive: did you mean 'SOL'?)"),
            std::string::npos)
      << r.err;
}

TEST_F(Messages, AnImplausibleAmountWarnsNamingTheLikelyUnit) {
  Outcome r = run_script(
      "local m = reconsim.load_default()\n"
      "m:lengthen_tendon('SEMIMEM', 1.5)\n");
  ASSERT_EQ(r.status, 0) << r.err;  // a warning, not an error: the script may mean it
  EXPECT_NE(r.err.find("script.lua:2: warning: lengthen_tendon: 1.5 m is more than half of "
                       "SEMIMEM's tendon slack length"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("write \"1.5 cm\""), std::string::npos) << r.err;

  r = run_script(
      "local m = reconsim.load_default()\n"
      "m:change_fiber_length('SOL', -25)\n");
  EXPECT_NE(r.err.find("warning: change_fiber_length: -25 m"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\"-25 mm\""), std::string::npos) << r.err;

  r = run_script(
      "local m = reconsim.load_default()\n"
      "m:osteotomy{segment = 'femur', point = {0, -0.3, 0}, normal = {0, 1, 0}, bones = false,\n"
      "            translate = {0, 5, 0},\n"
      "            rotate = {axis = {0, 1, 0}, angle = 0.785398, pivot = {0, -0.3, 0}}}\n");
  EXPECT_NE(r.err.find("warning: osteotomy rotate: angle: 0.785398 looks like radians (pi/4)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("warning: osteotomy: translate: 5 m is longer than"), std::string::npos)
      << r.err;

  // Plausible amounts, and amounts with their unit, say nothing.
  r = run_script(
      "local m = reconsim.load_default()\n"
      "m:lengthen_tendon('SEMIMEM', 0.015)\n"
      "m:lengthen_tendon('SEMIMEM', '1.5 cm')\n"
      "m:shorten_tendon('SOL', '2 cm')\n"
      "m:osteotomy{segment = 'femur', point = {0, -0.3, 0}, normal = {0, 1, 0}, bones = false,\n"
      "            translate = {0, '-5 mm', 0},\n"
      "            rotate = {axis = {0, 1, 0}, angle = 0.35, pivot = {0, -0.3, 0}}}\n"
      "m:undo()\n"
      "m:osteotomy{segment = 'femur', point = {0, -0.3, 0}, normal = {0, 1, 0}, bones = false,\n"
      "            rotate = {axis = {0, 1, 0}, angle = '0.785398 rad'}}\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

TEST_F(Messages, CsvNamesWithCommasAndQuotesAreQuoted) {
  const Outcome r = run_script(
      "reconsim.write_csv('OUT/curves.csv', {x = {1, 2}, curves = {['GMAX, \"upper\"'] = {3, 4}}})\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "out" / "curves.csv"), "x,\"GMAX, \"\"upper\"\"\"\n1,3\n2,4\n");
}

}  // namespace
}  // namespace reconsim
