// The rules every motion player shares (io/CoordinateMapping.h): which mapping a motion
// is played with when the user names none, how many frames drive a coordinate out of its
// range, and which frame a time outside the motion shows. On the shipped 1990 lower limb:
// hip_flexion's range is -10 to 120 degrees, knee_angle's -90 to 0, both clamped.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/ShippedModel.h"
#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"

namespace reconsim {
namespace {

using test::lower_limb;

// A motion in degrees with the given columns, one row a frame, at 0, 0.5, 1, ... s.
Motion motion_of(std::vector<std::string> columns, std::vector<std::vector<double>> rows) {
  Motion m;
  m.header = {"test", "version=1"};
  m.names = std::move(columns);
  for (std::size_t f = 0; f < rows.size(); ++f) m.time.push_back(0.5 * static_cast<double>(f));
  m.rows = std::move(rows);
  m.in_degrees = true;
  return m;
}

TEST(DefaultCoordinateMapping, AColumnNamedLikeACoordinateMeansIdentityByName) {
  const Model& model = lower_limb();
  const Motion motion = motion_of({"knee_angle", "pelvis_tilt"}, {{-30, 5}, {-60, 6}});
  EXPECT_TRUE(motion_names_model_coordinates(model, motion));
  const CoordinateMapping mapping = default_coordinate_mapping(model, motion);
  EXPECT_EQ(mapping.name, "identity by name");
  EXPECT_TRUE(mapping.entries.empty());
  EXPECT_TRUE(mapping.identity_by_name);

  // knee_angle drives its coordinate; pelvis_tilt, which the model lacks, drives nothing.
  const ResolvedMapping resolved = resolve_mapping(mapping, model, motion);
  ASSERT_EQ(resolved.maps.size(), 1u);
  EXPECT_EQ(resolved.maps[0].column, 0);
  EXPECT_EQ(resolved.maps[0].coordinate, model.find_coordinate("knee_angle"));
  EXPECT_EQ(resolved.unused, (std::vector<std::string>{"pelvis_tilt"}));

  // The text the user edits says the same: remarks only, no entry.
  const std::string text = default_coordinate_mapping_text(model, motion);
  EXPECT_EQ(text.front(), '#');
  EXPECT_TRUE(parse_coordinate_mapping(text, "mapping").entries.empty());
}

TEST(DefaultCoordinateMapping, WithoutSuchAColumnTheOpenSimGaitMappingPlaysTheWalk) {
  const Model& model = lower_limb();
  const Motion motion = motion_of({"hip_flexion_r", "pelvis_tx"}, {{20, 0.5}, {40, 0.6}});
  EXPECT_FALSE(motion_names_model_coordinates(model, motion));
  const CoordinateMapping mapping = default_coordinate_mapping(model, motion);
  EXPECT_EQ(mapping.name, "built-in opensim_gait_to_lower_limb_1990");
  EXPECT_EQ(format_coordinate_mapping(mapping),
            format_coordinate_mapping(opensim_gait_to_lower_limb_1990()));
  EXPECT_EQ(default_coordinate_mapping_text(model, motion), opensim_gait_to_lower_limb_1990_text());
}

TEST(ClampedFrameCounts, CountEachCoordinatesFramesOutsideItsRange) {
  const Model& model = lower_limb();
  // hip: 130 and 200 degrees are above 120; knee: -95 is below -90, -45 and 0 are inside.
  const Motion motion =
      motion_of({"hip_flexion", "knee_angle"}, {{20, -45}, {130, -95}, {200, 0}, {119, -89}});
  const ResolvedMapping resolved =
      resolve_mapping(default_coordinate_mapping(model, motion), model, motion);
  ASSERT_EQ(resolved.maps.size(), 2u);
  EXPECT_EQ(resolved.maps[0].coordinate, model.find_coordinate("hip_flexion"));
  EXPECT_EQ(resolved.maps[1].coordinate, model.find_coordinate("knee_angle"));
  EXPECT_EQ(clamped_frame_counts(model, motion, resolved), (std::vector<int>{2, 1}));
}

TEST(ClampedFrameCounts, AMotionInsideEveryRangeClampsNothing) {
  const Model& model = lower_limb();
  const Motion motion = motion_of({"hip_flexion"}, {{-10}, {0}, {120}});
  const ResolvedMapping resolved =
      resolve_mapping(default_coordinate_mapping(model, motion), model, motion);
  EXPECT_EQ(clamped_frame_counts(model, motion, resolved), (std::vector<int>{0}));
}

TEST(MotionFrameAt, ATimeShowsTheFrameAtOrBeforeItAndIsHeldOutsideTheMotion) {
  const Motion motion = motion_of({"hip_flexion"}, {{0}, {10}, {20}});  // 0, 0.5, 1 s
  EXPECT_EQ(motion_frame_at(motion, -2.0), 0u);  // before the start: the first frame
  EXPECT_EQ(motion_frame_at(motion, 0.0), 0u);
  EXPECT_EQ(motion_frame_at(motion, 0.49), 0u);
  EXPECT_EQ(motion_frame_at(motion, 0.5), 1u);
  EXPECT_EQ(motion_frame_at(motion, 0.99), 1u);
  EXPECT_EQ(motion_frame_at(motion, 1.0), 2u);
  EXPECT_EQ(motion_frame_at(motion, 7.5), 2u);  // after the end: the last frame
  EXPECT_EQ(motion_frame_at(Motion{}, 0.3), 0u);
}

}  // namespace
}  // namespace reconsim
