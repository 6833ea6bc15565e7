// Surgical edits of a model: each one a value with its parameters, validated
// against the model before anything changes, and written out as one line of the
// Lua procedure API (core/script binds the same names). Each family of operations
// keeps its four stages (validate, apply, the part it changes, its Lua line) in
// one file of core/surgery/operations/; this header and Operation.cpp dispatch.
//
// Units: every number an operation holds is SI (metres, newtons, radians), as the
// model is. Only the Lua text uses degrees, where the Lua API does: pennation
// angles, rotational coordinates' range limits, the constants of rotation dofs and
// wrap objects' rotations.
// Kinematic function knots are written in SI (radians, metres), as stored.
// Muscles, segments, coordinates, joints and functions are named; point and knot
// indices are 0-based here and 1-based in Lua.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/surgery/BoneCutter.h"
#include "reconsim/surgery/LuaText.h"

namespace reconsim {

// Set one of a muscle's own parameters (it then no longer inherits it).
// max_force > 0, optimal_fiber_length > 0, tendon_slack_length > 0,
// pennation_angle in [0, pi/2), activation in [0, 1], max_contraction_velocity > 0.
// Lua: m:muscle("SOL").max_force = 4000   (pennation_angle in degrees)
struct SetMuscleParameter {
  std::string muscle;
  MuscleParameter parameter = MuscleParameter::MaxForce;
  double value = 0.0;
};

enum class LengthUnit {
  Metres,   // new = old + amount
  Percent,  // new = old * (1 + amount / 100)
};

// Lengthen (amount > 0) or shorten (amount < 0) a tendon: its slack length, the
// inherited value when the muscle sets none. The result must stay > 0.
// Lua: m:lengthen_tendon("SOL", 0.01)   m:shorten_tendon("SOL", 0.01)
//      m:lengthen_tendon_percent("SOL", 5)   m:shorten_tendon_percent("SOL", 5)
struct ChangeTendonLength {
  std::string muscle;
  double amount = 0.0;
  LengthUnit unit = LengthUnit::Metres;
};

// Adaptation of the fibers (section 2.6): change the optimal fiber length the same
// way. The result must stay > 0.
// Lua: m:change_fiber_length("SOL", -0.005)   m:change_fiber_length_percent("SOL", -10)
struct ChangeFiberLength {
  std::string muscle;
  double amount = 0.0;
  LengthUnit unit = LengthUnit::Metres;
};

// Cut a muscle's tendon (it then carries no force), or repair it. Cutting a cut
// muscle or repairing an intact one is an error.
// Lua: m:tenotomy("GRA")   m:reverse_tenotomy("GRA")
struct Tenotomy {
  std::string muscle;
  bool cut = true;
};

// Insert a point before index `index` (0..point count; the count appends). The new
// point has no ranges.
// Lua: m:add_point("SOL", 2, {segment = "tibia", point = {x, y, z}})
struct AddPathPoint {
  std::string muscle;
  int index = 0;
  std::string segment;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

// Lua: m:move_point("SOL", 2, {x, y, z})
struct MovePathPoint {
  std::string muscle;
  int index = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

// A path keeps at least 2 points, and its ends have no ranges.
// Lua: m:delete_point("SOL", 2)
struct DeletePathPoint {
  std::string muscle;
  int index = 0;
};

// The point keeps its position numbers, now in the new segment's frame.
// Lua: m:set_point_segment("SOL", 2, "femur")
struct SetPointSegment {
  std::string muscle;
  int index = 0;
  std::string segment;
};

// The point counts only while `coordinate` is in [min, max] (SI; min <= max):
// replaces the point's range on that coordinate, or adds one. Not on a path's
// first or last point.
// Lua: m:set_point_range("RF", 2, "knee_angle", -171.9, -83.7)   (degrees if rotational)
struct SetPointRange {
  std::string muscle;
  int index = 0;
  std::string coordinate;
  double min = 0.0;
  double max = 0.0;
};

// Removes the point's range on `coordinate`, or all its ranges when it is empty.
// Lua: m:clear_point_range("RF", 2)   m:clear_point_range("RF", 2, "knee_angle")
struct ClearPointRange {
  std::string muscle;
  int index = 0;
  std::string coordinate;
};

// Tendon transfer: move the listed points (no indices: the insertion, the last
// point) to `segment`, at `positions` (one per point, in the segment's frame).
// Lua: m:transfer("TIBPOST", {segment = "calcn", point = {0.12, 0.02, 0}})
//      m:transfer("RF", {segment = "tibia", points = {3, 4}, positions = {{...}, {...}}})
struct TendonTransfer {
  std::string muscle;
  std::string segment;
  std::vector<int> points;  // empty: the insertion
  std::vector<Eigen::Vector3d> positions;
};

// Back to the muscle's definition as loaded (the session's original model).
// Lua: m:restore_muscle("SOL")
struct RestoreMuscle {
  std::string muscle;
};

// Kinematic function knots (SI). x must stay strictly increasing; at least 2 knots.
// Lua: m:move_function_point("f1", 3, x, y)   m:add_function_point("f1", x, y)
//      m:delete_function_point("f1", 3)
struct MoveFunctionPoint {
  std::string function;
  int index = 0;
  double x = 0.0;
  double y = 0.0;
};
struct AddFunctionPoint {
  std::string function;
  double x = 0.0;
  double y = 0.0;
};
struct DeleteFunctionPoint {
  std::string function;
  int index = 0;
};

// The constant of one term of a joint's dof (kTx..kR3; the term must be a constant).
// Lua: m:set_joint_constant("knee", "tx", 1, 0.0)   (degrees for r1, r2, r3)
struct SetJointConstant {
  std::string joint;
  int dof = kTx;
  int term = 0;
  double value = 0.0;
};

// A joint's rotation axis (0, 1, 2 for r1, r2, r3), stored normalized; not zero.
// Lua: m:set_joint_axis("ankle", "r1", {x, y, z})
struct SetJointAxis {
  std::string joint;
  int axis = 0;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

// Set a generalized coordinate: the value the model is posed at (its default
// value, which the joint file keeps), so that a pose belongs to the procedure and
// undoes with it. Finite, and inside the range when the coordinate is clamped.
// Lua: m:set_coordinate("knee_angle", -30)   (degrees if rotational)
// (m:set{...} only moves the current pose, as dragging a slider does, and is not
// recorded.)
struct SetCoordinate {
  std::string coordinate;
  double value = 0.0;
};

// Take a muscle out of the model altogether (undo puts it back where it was).
// Handles to it from Lua then report that it no longer exists.
// Lua: m:remove_muscle("GRA")
struct RemoveMuscle {
  std::string muscle;
};

// Back to the joint's definition as loaded (the session's original model), with
// every kinematic function its dofs use: a spline dragged in the joint editor is
// part of the joint as the user sees it. (A function shared with another joint
// goes back for that joint too.)
// Lua: m:restore_joint("knee")
struct RestoreJoint {
  std::string joint;
};

// Cut `segment` with a plane (point and normal in the segment's frame) and move one
// fragment: it becomes a new segment `new_segment`, attached to the cut segment by a new
// joint `new_joint` of constants that holds the repositioning
//   x_segment = R (x_fragment - pivot) + pivot + translation
// (R: `angle` about `axis` through `pivot`; all in the cut segment's frame, SI: metres,
// radians). Muscle path points, markers and wrap objects (by their centre) of the cut
// segment on the moving side of the plane, and the joints whose origin lies on that
// side, go with the fragment (their numbers unchanged:
// the fragment's frame is the segment's frame before the move). Distal is the side of
// the joints that lead away from the model's root (surgery/Osteotomy.h says how sides
// are decided). New segment and joint are appended.
// Lua: m:osteotomy{segment = "femur", point = {x, y, z}, normal = {x, y, z},
//        moving = "distal", translate = {x, y, z},
//        rotate = {axis = {x, y, z}, angle = 20, pivot = {x, y, z}}, name = "...", joint = "...",
//        bones = true, keep_fiber_lengths = false}
//      (angle in degrees)
struct Osteotomy {
  std::string segment;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
  enum class Moving { Distal, Proximal } moving = Moving::Distal;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  double angle = 0.0;
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  std::string new_segment;  // default (empty): "<segment>_distal" / "<segment>_proximal"
  std::string new_joint;    // default (empty): "<new_segment>_osteotomy"
  // Cut the segment's bone surfaces into the two fragments (surgery/BoneCutter.h says
  // how). Off for sweeps that only need the muscles (Lua: bones = false).
  bool cut_bones = true;
  // Keep each muscle's normalized fiber length at the model's default pose by changing
  // its tendon slack length (the surgeon's choice; Lua: keep_fiber_lengths = true).
  bool keep_fiber_lengths = false;
};

// Wraps. A muscle's wraps name the model's wrap objects (Model::wrap_objects, by
// name here); the objects themselves are edited in place, never added or removed,
// so that every muscle's reference to one stays valid.

// Put a wrap object in a muscle's ordered list of wraps, before wrap `index`
// (0..wrap count; the count appends). `first` and `last` are the 1-based path points
// it may act between (below 1: the first or the last point; Wrap.h), spanning at
// least one segment of the path: 1 <= first < last <= point count once the defaults
// are filled in. A muscle lists each object once.
// Lua: m:add_wrap("SEMIMEM", {object = "KnExt_at_fem_r", method = "hybrid",
//        range = {2, 4}, position = 1})
struct AddMuscleWrap {
  std::string muscle;
  std::string object;
  WrapMethod method = WrapMethod::Hybrid;
  int first = -1;
  int last = -1;
  int index = 0;
};

// Lua: m:remove_wrap("SEMIMEM", "KnExt_at_fem_r")
struct RemoveMuscleWrap {
  std::string muscle;
  std::string object;
};

// A wrap object's sizes (metres): only those its shape has (sphere: radius; cylinder:
// radius, length; ellipsoid: dimensions; torus: inner_radius, outer_radius), each
// finite and > 0 (wrap_object_problem, Wrap.h). Those left empty stay.
// Lua: m:set_wrap_size("KnExt_at_fem_r", {radius = 0.03, length = 0.1})
struct SetWrapSize {
  std::string object;
  std::optional<double> radius;
  std::optional<double> length;
  std::optional<Eigen::Vector3d> dimensions;
  std::optional<double> inner_radius;
  std::optional<double> outer_radius;
};

// Where a wrap object sits: its segment (the numbers are kept, now in the new
// segment's frame, as SetPointSegment does for a point), its translation (metres)
// and its body-fixed x-y-z rotation (radians; degrees in Lua). Those left empty stay.
// Lua: m:set_wrap_placement("KnExt_at_fem_r", {segment = "femur_r",
//        translation = {x, y, z}, rotation = {a, b, c}})
struct SetWrapPlacement {
  std::string object;
  std::optional<std::string> segment;
  std::optional<Eigen::Vector3d> translation;
  std::optional<Eigen::Vector3d> rotation;
};

// The side a path must pass on, in OpenSim's or SIMM's spelling (parse_wrap_quadrant).
// Lua: m:set_wrap_quadrant("KnExt_at_fem_r", "-y")
struct SetWrapQuadrant {
  std::string object;
  std::string quadrant;
};

// An inactive object is skipped by every path.
// Lua: m:set_wrap_active("KnExt_at_fem_r", false)
struct SetWrapActive {
  std::string object;
  bool active = true;
};

using Operation =
    std::variant<SetMuscleParameter, ChangeTendonLength, ChangeFiberLength, Tenotomy,
                 AddPathPoint, MovePathPoint, DeletePathPoint, SetPointSegment, SetPointRange,
                 ClearPointRange, TendonTransfer, RestoreMuscle, MoveFunctionPoint,
                 AddFunctionPoint, DeleteFunctionPoint, SetJointConstant, SetJointAxis,
                 SetCoordinate, RemoveMuscle, RestoreJoint, Osteotomy, AddMuscleWrap,
                 RemoveMuscleWrap, SetWrapSize, SetWrapPlacement, SetWrapQuadrant, SetWrapActive>;

// Throws std::invalid_argument with a message for the user when `op` cannot be
// applied to `model` (`original` is needed by RestoreMuscle and RestoreJoint).
void validate(const Model& model, const Model& original, const Operation& op);

// Validates, then applies. On an error the model is unchanged. An Osteotomy cuts
// the segment's bones with `bone_cutter` (BoneCutter.h); without one they stay
// whole.
void apply_operation(Model& model, const Model& original, const Operation& op,
                     const SegmentBoneCutter& bone_cutter = {});

// What an operation replaces: the whole muscle, joint, kinematic function or
// coordinate it edits (by index), or the whole list of muscles when it removes one.
// Kinematics: all joints and all kinematic functions, replaced as a whole (a
// RestoreJoint changes a joint and its functions; `index` is that joint). Model: the
// whole model (an Osteotomy adds a segment and a joint and moves points and joints;
// `index` is -1). Only Model changes the segments or the number of joints, so a State
// must be planned again (plan_kinematics) after it. WrapObject: one of
// Model::wrap_objects (`index`), replaced as a whole.
struct ModelPart {
  enum class Kind { Muscle, Joint, Function, Coordinate, MuscleList, Kinematics, Model, WrapObject };
  Kind kind = Kind::Muscle;
  int index = -1;
};
ModelPart part_changed_by(const Model& model, const Operation& op);  // after validate()

// The operation as one line of Lua on the model object `m`, no newline
// (`m:lengthen_tendon("SOL", 0.01)`). `model` gives coordinate kinds for units.
std::string to_lua(const Model& model, const Operation& op);

// (lua_quoted, lua_number, lua_degrees: LuaText.h.)

}  // namespace reconsim
