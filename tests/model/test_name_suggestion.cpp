// "Did you mean ...?" (model/NameSuggestion.h): the closest names, and the note
// that names are case-sensitive when only the case differs.
#include <gtest/gtest.h>

#include "reconsim/model/NameSuggestion.h"

namespace reconsim {
namespace {

const std::vector<std::string> kMuscles = {"SEMIMEM", "SEMITEN", "SOL",    "SOLSTIF",
                                           "GMED1",   "GMED2",   "GMED3",  "TIBANT",
                                           "TIBPOST", "RF",      "VASLAT", "PSOAS"};

TEST(NameSuggestion, ClosestNamesByEditDistanceBestFirst) {
  EXPECT_EQ(closest_names("SEMIMEN", kMuscles), (std::vector<std::string>{"SEMIMEM", "SEMITEN"}));
  // Only the closest: TIBANT (two letters off) is not offered beside TIBPOST.
  EXPECT_EQ(closest_names("TIBPST", kMuscles), (std::vector<std::string>{"TIBPOST"}));
  // A name written out in full finds its abbreviation.
  EXPECT_EQ(closest_names("soleus", kMuscles), (std::vector<std::string>{"SOL"}));
  // Case does not count against a name.
  EXPECT_EQ(closest_names("psoas", kMuscles).front(), "PSOAS");
  // At most the number asked for; the first ones in list order among equals.
  EXPECT_EQ(closest_names("GMED", kMuscles, 2), (std::vector<std::string>{"GMED1", "GMED2"}));
}

TEST(NameSuggestion, FarNamesAreNoSuggestion) {
  EXPECT_TRUE(closest_names("XYZZY_PLUGH", kMuscles).empty());
  EXPECT_TRUE(closest_names("", kMuscles).empty());
  EXPECT_TRUE(closest_names("SOL", {}).empty());
  // A one-letter name is not "close" to every other one-letter name.
  EXPECT_TRUE(closest_names("Q", {"RF", "X"}).empty());
  EXPECT_TRUE(closest_names(std::string(10000, 'S'), kMuscles).empty());
}

TEST(NameSuggestion, CaseOnlyDifferenceIsFound) {
  EXPECT_EQ(same_but_for_case("sol", kMuscles), std::optional<std::string>("SOL"));
  EXPECT_EQ(same_but_for_case("SOL", kMuscles), std::nullopt);  // that one exists
  EXPECT_EQ(same_but_for_case("soleus", kMuscles), std::nullopt);
}

TEST(NameSuggestion, MessagesSayWhatToType) {
  EXPECT_EQ(unknown_name_message("muscle", "soleus", {"SOLEUS", "TIBANT"}),
            "unknown muscle 'soleus' (names are case-sensitive: did you mean 'SOLEUS'?)");
  EXPECT_EQ(unknown_name_message("muscle", "SEMIMEN", kMuscles),
            "unknown muscle 'SEMIMEN' (did you mean 'SEMIMEM' or 'SEMITEN'?)");
  EXPECT_EQ(unknown_name_message("muscle", "GMED", kMuscles),
            "unknown muscle 'GMED' (did you mean 'GMED1', 'GMED2' or 'GMED3'?)");
  EXPECT_EQ(unknown_name_message("muscle", "XYZZY_PLUGH", kMuscles),
            "unknown muscle 'XYZZY_PLUGH'");
}

TEST(NameSuggestion, ModelNamesOfEachKind) {
  Model model;
  model.segments.push_back(Segment{});
  model.segments.back().name = "femur";
  model.coordinates.push_back(Coordinate{});
  model.coordinates.back().name = "knee_angle";
  Muscle muscle;
  muscle.name = "SOL";
  model.muscles.push_back(muscle);
  model.groups.push_back(MuscleGroup{});
  model.groups.back().name = "ankle_pf";
  EXPECT_EQ(unknown_name_message(model, ModelNameKind::Segment, "Femur"),
            "unknown segment 'Femur' (names are case-sensitive: did you mean 'femur'?)");
  EXPECT_EQ(unknown_name_message(model, ModelNameKind::Coordinate, "kneeangle"),
            "unknown coordinate 'kneeangle' (did you mean 'knee_angle'?)");
  EXPECT_EQ(unknown_name_message(model, ModelNameKind::Muscle, "sol"),
            "unknown muscle 'sol' (names are case-sensitive: did you mean 'SOL'?)");
  EXPECT_EQ(unknown_name_message(model, ModelNameKind::Group, "ankle_df"),
            "unknown muscle group 'ankle_df' (did you mean 'ankle_pf'?)");
}

}  // namespace
}  // namespace reconsim
