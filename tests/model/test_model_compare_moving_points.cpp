// compare_models sees a moving path point (PathPoint::moving): a component that moves
// in one model and not in the other, and a different function or coordinate.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reconsim/model/ModelCompare.h"

namespace reconsim {
namespace {

Model one_muscle() {
  Model m;
  m.segments = {Segment{"a"}, Segment{"b"}};
  Coordinate q;
  q.name = "q";
  q.range_min = -1.0;
  q.range_max = 1.0;
  Coordinate r = q;
  r.name = "r";
  m.coordinates = {q, r};
  m.functions = {{"f1", ScalarFunction(FunctionKind::Linear, {-1.0, 1.0}, {0.0, 0.1})},
                 {"f2", ScalarFunction(FunctionKind::Linear, {-1.0, 1.0}, {0.0, 0.2})}};
  Muscle muscle;
  muscle.name = "M";
  PathPoint p;
  p.segment = 0;
  PathPoint moving;
  moving.segment = 1;
  moving.moving[1] = PointMotion{0, 0};
  muscle.points = {p, moving};
  m.muscles = {muscle};
  return m;
}

bool mentions(const std::vector<std::string>& d, const std::string& text) {
  for (const std::string& line : d) {
    if (line.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(CompareMovingPoints, FindsEachDifference) {
  const Model a = one_muscle();
  EXPECT_EQ(compare_models(a, a), std::vector<std::string>{});
  Model fixed = a;
  fixed.muscles[0].points[1].moving[1].reset();
  EXPECT_TRUE(mentions(compare_models(a, fixed), "point 2 y motion: moving vs fixed"));
  Model other_function = a;
  other_function.muscles[0].points[1].moving[1]->function = 1;
  EXPECT_TRUE(mentions(compare_models(a, other_function), "point 2 y motion function"));
  Model other_coordinate = a;
  other_coordinate.muscles[0].points[1].moving[1]->coordinate = 1;
  EXPECT_TRUE(mentions(compare_models(a, other_coordinate), "point 2 y motion coordinate"));
}

}  // namespace
}  // namespace reconsim
