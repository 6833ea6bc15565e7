// What a host gives a script and gets back: print output
// through a callback, the open document as reconsim.document() with the operations
// the script applied to it, and m:save_procedure's script, which replays on its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/script/ScriptRunner.h"
#include "reconsim/surgery/SurgerySession.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

using test::file_bytes;

class ScriptDocument : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_document");
    options_.output_dir = (dir_ / "out").string();
    options_.default_model = test::shipped_model_dir();
    options_.read_dirs = {test::shipped_model_dir()};
  }
  void TearDown() override { fs::remove_all(dir_); }
  ScriptResult run(const std::string& code) {
    const fs::path path = dir_ / "script.lua";
    std::ofstream(path) << code;
    return ScriptRunner(options_).run_file(path.string());
  }
  fs::path dir_;
  ScriptOptions options_;
};

TEST_F(ScriptDocument, PrintAndWriteGoToTheHostsCallback) {
  std::string printed;
  options_.print = [&](const std::string& text) { printed += text; };
  const ScriptResult r = run("print('a', 1, nil, true)\nio.write('b', 2.5, '\\n')\nprint()\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(printed, "a\t1\tnil\ttrue\nb2.5\n\n");
}

TEST_F(ScriptDocument, TheDocumentsOperationsComeBackNetOfUndo) {
  const LoadedModel loaded = load_model(test::shipped_joint_file());
  options_.document = &loaded.model;
  options_.document_folder = loaded.model.folder;
  const ScriptResult r = run(
      "local d = reconsim.document()\n"
      "assert(rawequal(d, reconsim.document()))\n"
      "d:lengthen_tendon('SOL', 0.01)\n"
      "d:tenotomy('RF')\n"
      "d:undo()\n"
      "d:transfer('TIBPOST', {segment = 'calcn', point = {0.1, 0.03, 0}})\n"
      "local other = reconsim.load_default()\n"  // an independent model: not the document
      "other:tenotomy('GRA')\n");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.document_operations.size(), 2u);
  // Replayed onto the host's own session they give what the script saw.
  SurgerySession host(loaded.model);
  for (const Operation& op : r.document_operations) host.apply(op);
  EXPECT_NE(host.procedure().find("m:lengthen_tendon(\"SOL\", 0.01)"), std::string::npos);
  EXPECT_NE(host.procedure().find("m:transfer(\"TIBPOST\""), std::string::npos);
  EXPECT_EQ(host.procedure().find("tenotomy"), std::string::npos);
}

TEST_F(ScriptDocument, WithoutADocumentTheScriptIsToldHowToLoadAModel) {
  const ScriptResult r = run("reconsim.document()");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("no document is open"), std::string::npos) << r.error;
  EXPECT_TRUE(run("assert(#reconsim.load_default():muscles() > 0)").ok);
}

// m:save_procedure writes a script that loads its model, replays, and saves the
// result: run on its own it gives the same model files as the session saved.
TEST_F(ScriptDocument, ASavedProcedureReplaysOnItsOwn) {
  for (const std::string& load :
       {std::string("reconsim.load_default()"),
        "reconsim.load('" + test::shipped_joint_file() + "')"}) {
    fs::remove_all(dir_ / "out");
    fs::remove_all(dir_ / "replayed");
    const ScriptResult made = run(
        "local m = " + load + "\n"
        "m:lengthen_tendon('SOL', 0.01)\n"
        "m:set_coordinate('knee_angle', -20)\n"
        "m:osteotomy{segment = 'femur', point = {0, -0.3, 0}, normal = {0, 1, 0},\n"
        "            rotate = {axis = {0, 1, 0}, angle = 15}, bones = false}\n"
        "m:save('direct')\n"
        "m:save_procedure('saved.lua')\n");
    ASSERT_TRUE(made.ok) << made.error;
    const std::string saved = file_bytes(dir_ / "out/saved.lua");
    EXPECT_NE(saved.find("local m = reconsim.load"), std::string::npos) << saved;

    ScriptOptions replay = options_;
    replay.output_dir = (dir_ / "replayed").string();
    const ScriptResult again = ScriptRunner(replay).run_file((dir_ / "out/saved.lua").string());
    ASSERT_TRUE(again.ok) << again.error << "\n" << saved;
    for (const char* file : {"model.jnt", "model.msl"}) {
      EXPECT_EQ(file_bytes(dir_ / "replayed" / file), file_bytes(dir_ / "out/direct" / file)) << file;
      EXPECT_FALSE(file_bytes(dir_ / "replayed" / file).empty()) << file;
    }
  }
}

}  // namespace
}  // namespace reconsim
