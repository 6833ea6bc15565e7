// The shipped 1990 model for the surgery tests, and exact model equality.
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

// compare_models (exact) plus what it does not look at: the tenotomy flags.
inline std::vector<std::string> model_differences(const Model& a, const Model& b) {
  std::vector<std::string> d = compare_models(a, b);
  if (a.muscles.size() == b.muscles.size()) {
    for (std::size_t i = 0; i < a.muscles.size(); ++i) {
      if (a.muscles[i].tenotomized != b.muscles[i].tenotomized) {
        d.push_back("muscle " + a.muscles[i].name + ": tenotomized differs");
      }
    }
  }
  return d;
}

}  // namespace reconsim::test
