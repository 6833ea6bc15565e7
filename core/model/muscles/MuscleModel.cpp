#include "reconsim/model/muscles/MuscleModel.h"

#include <stdexcept>

#include "reconsim/model/MuscleTendon.h"
#include "reconsim/model/muscles/Millard2012Muscle.h"
#include "reconsim/model/muscles/Schutte1993Muscle.h"
#include "reconsim/model/muscles/Thelen2003Muscle.h"

namespace reconsim {

namespace {

struct Kind {
  const char* name;
  std::shared_ptr<const MuscleModel> (*build)(const MuscleModelProperties&);
};

// Every muscle model, by its .osim class.
const Kind kKinds[] = {
    {Millard2012Muscle::kKind, &Millard2012Muscle::from_properties},
    {Thelen2003Muscle::kKind, &Thelen2003Muscle::from_properties},
    {Schutte1993Muscle::kKind, &Schutte1993Muscle::from_properties},
};

}  // namespace

MuscleTendonEquilibrium MuscleModel::solve_isometric(const MuscleTendonParameters& p,
                                                     double lmt) const {
  return solve_isometric(p, lmt, -1.0);
}

bool is_muscle_model_kind(const std::string& kind) {
  for (const Kind& k : kKinds) {
    if (kind == k.name) return true;
  }
  return false;
}

std::shared_ptr<const MuscleModel> make_muscle_model(const std::string& kind,
                                                     const MuscleModelProperties& properties,
                                                     std::vector<std::string>* ignored) {
  for (const Kind& k : kKinds) {
    if (kind != k.name) continue;
    std::shared_ptr<const MuscleModel> model = k.build(properties);
    if (ignored) {  // the names the model did not take
      const MuscleModelProperties used = model->properties();
      for (const auto& entry : properties) {
        if (!has_property(used, entry.first)) ignored->push_back(entry.first);
      }
    }
    return model;
  }
  throw std::invalid_argument("no muscle model of class " + kind);
}

double property_or(const MuscleModelProperties& properties, const std::string& name,
                   double fallback) {
  for (const auto& [n, v] : properties) {
    if (n == name) return v;
  }
  return fallback;
}

bool has_property(const MuscleModelProperties& properties, const std::string& name) {
  for (const auto& entry : properties) {
    if (entry.first == name) return true;
  }
  return false;
}

}  // namespace reconsim
