// The osteotomy tool's account of what moves with the fragment names the wrap
// objects that go with it, as the operation then moves them (tests/surgery tests the
// move itself), on the shipped model with wrap surfaces (tests/surgery/SurgeryFixture.h).
#include <gtest/gtest.h>

#include "osteotomy/OsteotomyAnalysis.h"
#include "surgery/SurgeryFixture.h"

using namespace reconsim;

namespace {

Osteotomy femoral_cut(Osteotomy::Moving moving) {
  Osteotomy o;
  o.segment = "femur";
  o.point = {0.0, -0.3, 0.0};
  o.normal = {0.0, 1.0, 0.0};
  o.moving = moving;
  o.cut_bones = false;
  return o;
}

TEST(OsteotomyAnalysisWraps, TheMovingSideNamesTheWrapObjectsTheCutCarries) {
  const Model& model = test::shipped_model_with_wraps();
  for (const auto moving : {Osteotomy::Moving::Distal, Osteotomy::Moving::Proximal}) {
    const Osteotomy cut = femoral_cut(moving);
    const osteotomy::MovingSide side = osteotomy::moving_side(model, cut);
    // What the operation does: the objects it puts on the new segment.
    Model after = model;
    apply_operation(after, model, cut);
    const int fragment = static_cast<int>(after.segments.size()) - 1;
    std::vector<std::string> carried;
    for (const WrapObject& o : after.wrap_objects) {
      if (o.segment == fragment) carried.push_back(o.name);
    }
    EXPECT_EQ(side.wrap_objects, carried);
    EXPECT_EQ(side.wrap_objects,
              (std::vector<std::string>{moving == Osteotomy::Moving::Distal ? "KneeCylinder"
                                                                            : "Trochanter"}));
  }
  // The tibia's ellipsoid and the pelvis's torus are not on the cut segment.
  EXPECT_TRUE(osteotomy::moving_side(test::shipped_model(), femoral_cut(Osteotomy::Moving::Distal))
                  .wrap_objects.empty());
}

}  // namespace
