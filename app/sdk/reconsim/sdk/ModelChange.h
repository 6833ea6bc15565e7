// What an edit changed in a session's model, so that a tool can refresh only
// that part (Slicer's typed scene events).
#pragma once

#include <QMetaType>

namespace reconsim::sdk {

struct ModelChange {
  enum class Kind {
    Muscle,      // model().muscles[index] was replaced
    Joint,       // model().joints[index]
    Function,    // model().functions[index]
    Coordinate,  // model().coordinates[index] (its default value, range, ...)
    MuscleList,  // muscles were removed or put back: indices may have moved
    Everything,  // a different model (opened, restored, or another document)
    // Since API 1.1. Joints and kinematic functions: any of model().joints and
    // model().functions may have been replaced (a joint restored with its
    // functions); index is the joint the edit was about. Counts are unchanged.
    Kinematics,
  };
  Kind kind = Kind::Everything;
  int index = -1;
};

}  // namespace reconsim::sdk

Q_DECLARE_METATYPE(reconsim::sdk::ModelChange)
