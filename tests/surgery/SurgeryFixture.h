// The shipped 1990 model for the surgery tests, the same with wrap surfaces, and
// exact model equality.
#pragma once

#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/surgery/SurgerySession.h"

namespace reconsim::test {

inline const Model& shipped_model() {
  static const Model model =
      load_model(RECONSIM_SOURCE_DIR "/resources/models/lower_limb_1990").model;
  return model;
}

// compare_models (exact) plus what it does not look at: the tenotomy flags, the
// wrap objects and the muscles' wraps.
inline std::vector<std::string> model_differences(const Model& a, const Model& b) {
  std::vector<std::string> d = compare_models(a, b);
  if (a.muscles.size() == b.muscles.size()) {
    for (std::size_t i = 0; i < a.muscles.size(); ++i) {
      if (a.muscles[i].tenotomized != b.muscles[i].tenotomized) {
        d.push_back("muscle " + a.muscles[i].name + ": tenotomized differs");
      }
      if (a.muscles[i].wraps != b.muscles[i].wraps) {
        d.push_back("muscle " + a.muscles[i].name + ": wraps differ");
      }
    }
  }
  if (a.wrap_objects.size() != b.wrap_objects.size()) {
    d.push_back("the number of wrap objects differs");
  } else {
    for (std::size_t i = 0; i < a.wrap_objects.size(); ++i) {
      if (!(a.wrap_objects[i] == b.wrap_objects[i])) {
        d.push_back("wrap object " + a.wrap_objects[i].name + " differs");
      }
    }
  }
  return d;
}

// The shipped model with one wrap surface of each shape (the readers of wrapped
// models are tested in tests/io; these tests need only the description):
//  - KneeCylinder on the femur at the knee (y = -0.4), its axis along z, quadrant +x,
//    wrapped by VASLAT between its points 2 and 5 and by MEDGAS over its whole path;
//  - Trochanter, a sphere on the femur near the hip (y = -0.05), wrapped by VASLAT too;
//  - TibialPlateau, an ellipsoid on the tibia, wrapped by SAR;
//  - PelvicRing, a torus on the pelvis, wrapped by nothing.
inline Model with_wraps(Model model) {
  auto object = [&](const char* name, WrapShape shape, const char* segment,
                    const Eigen::Vector3d& translation) {
    WrapObject o;
    o.name = name;
    o.shape = shape;
    o.segment = model.find_segment(segment);
    o.translation = translation;
    model.wrap_objects.push_back(o);
    return static_cast<int>(model.wrap_objects.size()) - 1;
  };
  const int knee = object("KneeCylinder", WrapShape::Cylinder, "femur", {0.0, -0.4, 0.0});
  model.wrap_objects[knee].radius = 0.025;
  model.wrap_objects[knee].length = 0.1;
  model.wrap_objects[knee].xyz_body_rotation = {0.0, 0.0, 0.1};
  model.wrap_objects[knee].quadrant = WrapQuadrant{0, +1};
  const int trochanter = object("Trochanter", WrapShape::Sphere, "femur", {0.0, -0.05, 0.03});
  model.wrap_objects[trochanter].radius = 0.03;
  const int plateau = object("TibialPlateau", WrapShape::Ellipsoid, "tibia", {0.0, -0.05, 0.0});
  model.wrap_objects[plateau].dimensions = {0.04, 0.03, 0.02};
  model.wrap_objects[plateau].method = WrapMethod::Midpoint;
  object("PelvicRing", WrapShape::Torus, "pelvis", {-0.05, 0.0, 0.05});

  auto wrap = [&](const char* muscle, int o, int first, int last) {
    MuscleWrap w;
    w.object = o;
    w.first = first;
    w.last = last;
    model.muscles[model.find_muscle(muscle)].wraps.push_back(w);
  };
  wrap("VASLAT", knee, 2, 5);
  wrap("VASLAT", trochanter, 1, 2);
  wrap("MEDGAS", knee, -1, -1);
  wrap("SAR", plateau, -1, -1);
  model.muscles[model.find_muscle("SAR")].wraps.back().method = WrapMethod::Midpoint;
  return model;
}

inline const Model& shipped_model_with_wraps() {
  static const Model model = with_wraps(shipped_model());
  return model;
}

}  // namespace reconsim::test
