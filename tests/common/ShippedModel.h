// The shipped 1990 lower-limb model, loaded once for the tests that evaluate it.
#pragma once

#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"

namespace reconsim::test {

inline const Model& lower_limb() {
  static const Model model = load_model(shipped_model_dir()).model;
  return model;
}

inline int coordinate(const char* name) {
  const int index = lower_limb().find_coordinate(name);
  if (index < 0) throw std::invalid_argument(std::string("no coordinate ") + name);
  return index;
}

inline int muscle(const char* name) {
  const int index = lower_limb().find_muscle(name);
  if (index < 0) throw std::invalid_argument(std::string("no muscle ") + name);
  return index;
}

inline std::vector<int> group(const char* name) {
  const int index = lower_limb().find_group(name);
  if (index < 0) throw std::invalid_argument(std::string("no group ") + name);
  return lower_limb().groups[index].muscles;
}

}  // namespace reconsim::test
