// Wraps from Lua: the wrap objects and a muscle's wraps as scripts read them, the
// wrap edits as operations of the model (the same as those made in C++, undoable),
// the procedure's lines replaying to the same model, and bad input as Lua errors.
// The model is a host's document (reconsim.document()), the shipped model with one
// wrap surface of each shape (tests/surgery/SurgeryFixture.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/TestPaths.h"
#include "reconsim/model/Units.h"
#include "reconsim/script/ScriptRunner.h"
#include "surgery/SurgeryFixture.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

using test::model_differences;
using test::shipped_model_with_wraps;

class LuaWraps : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_lua_wraps");
    options_.output_dir = (dir_ / "out").string();
    options_.default_model = test::shipped_model_dir();
    options_.read_dirs = {test::shipped_model_dir()};
    options_.document = &shipped_model_with_wraps();
  }
  void TearDown() override { fs::remove_all(dir_); }
  ScriptResult run(const std::string& code) {
    const fs::path path = dir_ / "script.lua";
    std::ofstream(path) << "local m = reconsim.document()\n" << code;
    return ScriptRunner(options_).run_file(path.string());
  }
  // The model the script's operations make of the document.
  Model edited(const ScriptResult& r) {
    SurgerySession host(shipped_model_with_wraps());
    for (const Operation& op : r.document_operations) host.apply(op);
    return host.model();
  }
  fs::path dir_;
  ScriptOptions options_;
};

TEST_F(LuaWraps, ScriptsReadTheWrapObjectsAndEachMusclesWraps) {
  const ScriptResult r = run(R"lua(
    local names = m:wrap_objects()
    assert(#names == 4 and names[1] == "KneeCylinder" and names[4] == "PelvicRing", #names)
    local knee = m:wrap_object("KneeCylinder")
    assert(knee.name == "KneeCylinder" and knee.shape == "cylinder" and knee.segment == "femur")
    assert(knee.radius == 0.025 and knee.length == 0.1 and knee.dimensions == nil)
    assert(knee.translation[1] == 0 and knee.translation[2] == -0.4 and knee.translation[3] == 0)
    assert(math.abs(knee.rotation[3] - 0.1 * 180 / math.pi) < 1e-12, knee.rotation[3])
    assert(knee.quadrant == "x" and knee.active == true and knee.method == "hybrid")
    local plateau = m:wrap_object("TibialPlateau")
    assert(plateau.shape == "ellipsoid" and plateau.radius == nil and plateau.method == "midpoint")
    assert(plateau.dimensions[1] == 0.04 and plateau.dimensions[2] == 0.03)
    local ring = m:wrap_object("PelvicRing")
    assert(ring.shape == "torus" and ring.inner_radius == 0.01 and ring.outer_radius == 0.05)
    assert(m:wrap_object("Trochanter").radius == 0.03 and m:wrap_object("Trochanter").quadrant == "all")

    local wraps = m:muscle("VASLAT"):wraps()
    assert(#wraps == 2, #wraps)
    assert(wraps[1].object == "KneeCylinder" and wraps[1].shape == "cylinder")
    assert(wraps[1].method == "hybrid" and wraps[1].range[1] == 2 and wraps[1].range[2] == 5)
    assert(wraps[2].object == "Trochanter" and wraps[2].range[1] == 1 and wraps[2].range[2] == 2)
    local sar = m:muscle("SAR"):wraps()
    assert(#sar == 1 and sar[1].method == "midpoint" and sar[1].range[1] == -1 and sar[1].range[2] == -1)
    assert(#m:muscle("RF"):wraps() == 0)

    -- The wraps a path touches are wraps it lists, each after one of its points.
    for _, name in ipairs({"VASLAT", "MEDGAS", "SAR"}) do
      local listed = {}
      for _, w in ipairs(m:muscle(name):wraps()) do listed[w.object] = true end
      for _, c in ipairs(m:muscle(name):active_wraps()) do
        assert(listed[c.object], c.object)
        assert(c.after_point >= 1 and c.arc >= 0 and #c.r1 == 3 and #c.r2 == 3)
      end
    end
  )lua");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.document_operations.empty());
}

TEST_F(LuaWraps, EditsAreTheOperationsAndTheirProcedureReplays) {
  const ScriptResult r = run(R"lua(
    m:add_wrap("RF", {object = "KneeCylinder", range = {2, -1}})
    m:add_wrap("VASLAT", {object = "TibialPlateau", method = "axial", position = 1})
    m:add_wrap("MEDGAS", {object = "Trochanter"})
    m:remove_wrap("MEDGAS", "Trochanter")
    m:set_wrap_size("KneeCylinder", {radius = 0.03, length = 0.12})
    m:set_wrap_size("TibialPlateau", {dimensions = {0.05, 0.04, 0.03}})
    m:set_wrap_placement("PelvicRing", {segment = "femur", translation = {0, -0.1, 0},
                                        rotation = {10, -20, 30}})
    m:set_wrap_quadrant("Trochanter", "-z")
    m:set_wrap_active("KneeCylinder", false)
    assert(m:wrap_object("KneeCylinder").active == false)
    assert(m:wrap_object("PelvicRing").segment == "femur")
    assert(math.abs(m:wrap_object("PelvicRing").rotation[2] + 20) < 1e-12)
    assert(#m:muscle("VASLAT"):wraps() == 3 and m:muscle("VASLAT"):wraps()[1].object == "TibialPlateau")
    m:set_wrap_active("KneeCylinder", true)
    m:undo()
    assert(m:wrap_object("KneeCylinder").active == false)
  )lua");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.document_operations.size(), 9u);

  // The same edits made in C++.
  SurgerySession expected(shipped_model_with_wraps());
  expected.apply(AddMuscleWrap{"RF", "KneeCylinder", WrapMethod::Hybrid, 2, -1, 0});
  expected.apply(AddMuscleWrap{"VASLAT", "TibialPlateau", WrapMethod::Axial, -1, -1, 0});
  expected.apply(AddMuscleWrap{"MEDGAS", "Trochanter", WrapMethod::Hybrid, -1, -1, 1});
  expected.apply(RemoveMuscleWrap{"MEDGAS", "Trochanter"});
  SetWrapSize knee;
  knee.object = "KneeCylinder";
  knee.radius = 0.03;
  knee.length = 0.12;
  expected.apply(knee);
  SetWrapSize plateau;
  plateau.object = "TibialPlateau";
  plateau.dimensions = Eigen::Vector3d(0.05, 0.04, 0.03);
  expected.apply(plateau);
  SetWrapPlacement ring;
  ring.object = "PelvicRing";
  ring.segment = "femur";
  ring.translation = Eigen::Vector3d(0, -0.1, 0);
  ring.rotation = Eigen::Vector3d(degrees_to_radians(10), degrees_to_radians(-20),
                                  degrees_to_radians(30));
  expected.apply(ring);
  expected.apply(SetWrapQuadrant{"Trochanter", "-z"});
  expected.apply(SetWrapActive{"KneeCylinder", false});
  const Model made = edited(r);
  EXPECT_EQ(model_differences(made, expected.model()), std::vector<std::string>{});
  EXPECT_FALSE(made.wrap_objects[made.find_wrap_object("KneeCylinder")] ==
               shipped_model_with_wraps().wrap_objects[0]);

  // The procedure's lines, run on the original model as m, make the same model.
  SurgerySession host(shipped_model_with_wraps());
  for (const Operation& op : r.document_operations) host.apply(op);
  const std::string procedure = host.procedure();
  EXPECT_NE(procedure.find("m:set_wrap_placement(\"PelvicRing\", {segment = \"femur\", "
                           "translation = {0, -0.1, 0}, rotation = {10, -20, 30}})"),
            std::string::npos)
      << procedure;
  const ScriptResult replay = run(procedure);
  ASSERT_TRUE(replay.ok) << replay.error << "\n" << procedure;
  EXPECT_EQ(model_differences(edited(replay), made), std::vector<std::string>{});
}

TEST_F(LuaWraps, BadInputIsALuaErrorThatSaysWhatIsWrong) {
  const ScriptResult r = run(R"lua(
    local function fails(words, f, ...)
      local ok, message = pcall(f, ...)
      assert(not ok, "accepted: " .. words)
      assert(message:find(words, 1, true), "'" .. message .. "' lacks '" .. words .. "'")
    end
    fails("unknown wrap object 'Knee' (did you mean 'KneeCylinder'?)", m.wrap_object, m, "Knee")
    fails("unknown wrap object 'KneeCylindr'", m.add_wrap, m, "RF", {object = "KneeCylindr"})
    fails("add_wrap needs object = NAME", m.add_wrap, m, "RF", {})
    fails("unknown key 'objcet' (did you mean 'object'?)", m.add_wrap, m, "RF", {objcet = "x"})
    fails("method must be \"hybrid\", \"midpoint\" or \"axial\"", m.add_wrap, m, "RF",
          {object = "KneeCylinder", method = "spiral"})
    fails("range must be {first, last}", m.add_wrap, m, "RF", {object = "KneeCylinder", range = {1}})
    fails("is not within its points", m.add_wrap, m, "RF", {object = "KneeCylinder", range = {1, 99}})
    fails("cannot be put at position 3", m.add_wrap, m, "RF", {object = "KneeCylinder", position = 3})
    fails("unknown muscle 'rf'", m.add_wrap, m, "rf", {object = "KneeCylinder"})
    fails("does not wrap over Trochanter", m.remove_wrap, m, "RF", "Trochanter")
    fails("a cylinder's radius must be > 0", m.set_wrap_size, m, "KneeCylinder", {radius = 0})
    fails("a sphere's radius must be > 0", m.set_wrap_size, m, "Trochanter", {radius = -0.01})
    fails("it has no radius (its sizes: dimensions)", m.set_wrap_size, m, "TibialPlateau", {radius = 1})
    fails("radius must be a number", m.set_wrap_size, m, "Trochanter", {radius = "big"})
    fails("dimensions must be a table of 3 numbers", m.set_wrap_size, m, "TibialPlateau", {dimensions = {1, 2}})
    fails("unknown segment 'femr'", m.set_wrap_placement, m, "KneeCylinder", {segment = "femr"})
    fails("unknown key 'rotate'", m.set_wrap_placement, m, "KneeCylinder", {rotate = {0, 0, 0}})
    fails("unknown quadrant 'up'", m.set_wrap_quadrant, m, "KneeCylinder", "up")
    fails("boolean expected", m.set_wrap_active, m, "KneeCylinder", "no")
    fails("Model:add_wrap is a method", m.add_wrap, "RF", {object = "KneeCylinder"})
  )lua");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.document_operations.empty());
}

}  // namespace
}  // namespace reconsim
