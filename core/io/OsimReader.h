// Importing an OpenSim model (.osim, XML): OpenSim 4 files (JointSet, sockets,
// PhysicalOffsetFrames) and the older files that keep each joint inside its child
// body (Version 20303 and 30000), where they say the same things.
//
// What maps to the model, exactly:
//   * Ground is the root segment "ground"; each Body is a segment of that name, its
//     meshes (attached_geometry Mesh mesh_file, or 3.x VisibleObject geometry files)
//     its bone files, scaled by their scale_factors, its MarkerSet markers its markers.
//   * A CustomJoint's SpatialTransform (Simbody's function-based mobilizer: the three
//     rotations body-fixed, R = R1 R2 R3, then the three translations along the parent
//     frame's axes) is our joint with order `t r1 r2 r3`. A translation axis that is
//     not x, y or z adds its function, scaled by each component, to tx, ty and tz.
//     PinJoint, WeldJoint, FreeJoint, BallJoint, GimbalJoint, UniversalJoint,
//     SliderJoint and PlanarJoint are the same transform with their fixed axes.
//   * The joint's parent and child frames: a parent frame without rotation is folded
//     into the joint's translation constants; otherwise a massless segment
//     "<joint>_parent_offset" is placed by a joint of constants. A child frame that
//     is not the body's own frame gets a segment "<joint>_child_offset" and a joint of
//     constants from it to the body (the inverse of the frame). Joints without
//     coordinates are one joint of constants.
//   * Coordinates keep their names, ranges, defaults, clamped and locked; the motion
//     type is 3.x's motion_type or, in 4.x, translational when a translation uses it.
//   * Muscles (Thelen2003Muscle, Millard2012EquilibriumMuscle, Schutte1993Muscle,
//     Delp1990Muscle) keep their names, paths (PathPoint, ConditionalPathPoint with
//     its range, MovingPathPoint with its functions), groups and parameters.
//     Thelen2003Muscle and Millard2012EquilibriumMuscle get their own model
//     (core/model/muscles: analytic and quintic Bezier curves, OpenSim's equilibrium)
//     from the file's properties, and their curves sampled for display and SIMM;
//     Schutte's and Delp's curves are the file's functions.
// What cannot be expressed (an unsupported joint or function type, a reversed joint,
// a body or frame that is missing) is refused with a ParseError at its line; what is
// read but not used (wrap objects, constraints, other forces, display settings) and
// what is not understood gives a warning with its line.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "reconsim/io/ModelReader.h"

namespace reconsim {

struct OsimImport {
  LoadedModel loaded;  // dialect is Dialect::Simm (what the model would be saved as)
  int version = 0;     // OpenSimDocument Version (20303, 30000, 40000, ...)
};

// Throws ParseError (file:line) for malformed XML and for what cannot be imported.
OsimImport import_osim(const std::string& path);

// import_osim(path).loaded: what load_model() returns for a SIMM model.
LoadedModel read_osim(const std::string& path);

}  // namespace reconsim
