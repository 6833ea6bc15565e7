// Exporting a model to OpenSim 4 (.osim, XML), so that a model
// operated on here goes back to OpenSim. OsimReader.h reads the file back into an
// equal model: the same muscle-tendon lengths and moment arms at every pose.
//
// How SIMM's semantics become OpenSim's, exactly:
//   * The root segment is Ground when it is called "ground"; otherwise Ground holds
//     nothing and the root is welded to it by a joint of constants.
//   * A joint is a CustomJoint. Simbody's function-based mobilizer applies the three
//     rotations body-fixed, then the three translations along the parent's axes:
//     SIMM's order `t r1 r2 r3` (any order of the rotations, as long as the
//     translation comes first). Rotations before the translation (`r3 t r1 r2`) go on
//     a first CustomJoint to a massless body "<joint>_frame", the translation and
//     the rest on a second.
//   * A dof is a Constant or one function of one coordinate (SimmSpline for SIMM's
//     natural cubic spline, PiecewiseLinearFunction for a linear one).
//   * OpenSim lets only its own joint's TransformAxes use a coordinate. A coordinate
//     that drives several joints (the 1990 knee angle moves the tibia and the
//     patella) belongs to the first; each other joint gets its own copy
//     "<coordinate>_in_<joint>" tied to it by a CoordinateCouplerConstraint with the
//     identity LinearFunction, which the reader folds back.
//   * Muscles are Schutte1993Muscle_Deprecated, the muscle that carries SIMM's curves
//     as functions; path points are PathPoint, ConditionalPathPoint (one range) and
//     MovingPathPoint. Markers go to the MarkerSet, bone files to Mesh elements
//     (with their scale_factors).
//   * Wrap objects go to their body's (or Ground's) WrapObjectSet as WrapSphere,
//     WrapCylinder, WrapEllipsoid or WrapTorus; a muscle's wraps to its
//     GeometryPath's PathWrapSet, each PathWrap with its object, method and range.
// Refused, with the reason (std::invalid_argument): a dof that is a sum of several
// terms, a step function, a joint listed child first, a path point with more than one
// range, a coordinate that no joint uses.
#pragma once

#include <ostream>
#include <string>

#include "reconsim/model/Model.h"

namespace reconsim {

void write_osim(const Model& model, std::ostream& out);

// Writes through a temporary file and a rename, so a failed export never destroys
// an existing file. Refuses (std::runtime_error) to replace one unless `overwrite`.
void export_osim(const Model& model, const std::string& path, bool overwrite = false);

}  // namespace reconsim
