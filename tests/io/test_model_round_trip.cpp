// Read, write, read: the later-dialect writer loses nothing and is deterministic.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/model/ModelCompare.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

class RoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = test::fresh_test_dir("reconsim_round_trip");
  }
  void TearDown() override { fs::remove_all(directory_); }

  static std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static std::string written(const Model& model) {
    std::ostringstream out;
    write_joint_file(model, out, "m.msl");
    write_muscle_file(model, out);
    return out.str();
  }

  fs::path directory_;
};

TEST_F(RoundTrip, ReadWriteReadGivesAnEqualModel) {
  int copy = 0;
  for (const std::string& source :
       {test::shipped_model_dir(), test::fixture_1990_joint_file()}) {
    SCOPED_TRACE(source);
    const LoadedModel original = load_model(source);
    const SavedFiles saved =
        save_model(original.model, (directory_ / std::to_string(++copy)).string(), "m");
    const LoadedModel again = load_model(saved.joint_file);
    EXPECT_EQ(again.dialect, Dialect::Simm);
    CompareOptions options;
    // A later-dialect file reads back bit for bit; radians from a 1990 file may move
    // by the last bit on their way through degrees.
    options.relative_tolerance = original.dialect == Dialect::Simm ? 0.0 : 1e-15;
    const auto differences = compare_models(original.model, again.model, options);
    for (const std::string& d : differences) ADD_FAILURE() << d;
  }
}

TEST_F(RoundTrip, WritingTheSameModelTwiceGivesIdenticalBytes) {
  const LoadedModel model = load_model(test::shipped_model_dir());
  const SavedFiles first = save_model(model.model, (directory_ / "a").string(), "m");
  const SavedFiles second = save_model(model.model, (directory_ / "b").string(), "m");
  EXPECT_EQ(read_text(first.joint_file), read_text(second.joint_file));
  EXPECT_EQ(read_text(first.muscle_file), read_text(second.muscle_file));
  EXPECT_EQ(written(model.model), written(model.model));
}

TEST_F(RoundTrip, WrittenFilesAreAFixedPoint) {
  const LoadedModel model = load_model(test::shipped_model_dir());
  const SavedFiles first = save_model(model.model, (directory_ / "a").string(), "m");
  const LoadedModel again = load_model(first.joint_file);
  const SavedFiles second = save_model(again.model, (directory_ / "b").string(), "m");
  EXPECT_EQ(read_text(first.joint_file), read_text(second.joint_file));
  EXPECT_EQ(read_text(first.muscle_file), read_text(second.muscle_file));
}

TEST_F(RoundTrip, InheritanceFromTheDefaultMuscleSurvives) {
  const LoadedModel model = load_model(test::shipped_model_dir());
  const SavedFiles saved = save_model(model.model, directory_.string(), "m");
  const std::string muscles = read_text(saved.muscle_file);
  // Only the default muscle and SOLSTIF write a tendon curve.
  std::size_t count = 0;
  for (std::size_t at = 0; (at = muscles.find("begintendonforcelengthcurve", at)) !=
                           std::string::npos;
       ++at) {
    ++count;
  }
  EXPECT_EQ(count, 2u);
  const LoadedModel again = load_model(saved.joint_file);
  const int sol = again.model.find_muscle("SOL");
  EXPECT_FALSE(again.model.muscles[sol].curve(MuscleCurve::ActiveForceLength).has_value());
  EXPECT_FALSE(again.model.muscles[sol].parameter(MuscleParameter::Activation).has_value());
  EXPECT_TRUE(again.model.default_muscle->curve(MuscleCurve::ActiveForceLength).has_value());
}

TEST_F(RoundTrip, SavingNeverReplacesExistingFilesUnlessAsked) {
  const LoadedModel model = load_model(test::shipped_model_dir());
  fs::create_directories(directory_);
  const std::string joint_file = (directory_ / "m.jnt").string();
  std::ofstream(joint_file) << "user data";
  EXPECT_THROW(save_model(model.model, directory_.string(), "m"), std::runtime_error);
  EXPECT_EQ(read_text(joint_file), "user data");
  EXPECT_FALSE(fs::exists(directory_ / "m.msl"));
  save_model(model.model, directory_.string(), "m", /*overwrite=*/true);
  EXPECT_NE(read_text(joint_file), "user data");
  EXPECT_FALSE(test::temporary_left_for(directory_ / "m.jnt"));
  EXPECT_FALSE(test::temporary_left_for(directory_ / "m.msl"));
}

}  // namespace
}  // namespace reconsim
