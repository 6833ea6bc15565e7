#include "reconsim/io/OsimWriter.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "reconsim/io/AtomicFile.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/State.h"
#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {

namespace {

[[noreturn]] void refuse(const std::string& reason) {
  throw std::invalid_argument("cannot export to OpenSim: " + reason);
}

std::string numbers(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : " ") + format_number(v);
  return text;
}

std::string numbers(const std::vector<double>& values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : " ") + format_number(v);
  return text;
}

std::string vector_text(const Eigen::Vector3d& v) {
  return numbers({v.x(), v.y(), v.z()});
}

pugi::xml_node add_text(pugi::xml_node parent, const char* name, const std::string& text) {
  pugi::xml_node node = parent.append_child(name);
  node.append_child(pugi::node_pcdata).set_value(text.c_str());
  return node;
}

pugi::xml_node named_child(pugi::xml_node parent, const char* type, const std::string& name) {
  pugi::xml_node node = parent.append_child(type);
  node.append_attribute("name") = name.c_str();
  return node;
}

// A function of the model as OpenSim's element named `name`.
void add_function(pugi::xml_node parent, const ScalarFunction& f, const std::string& what,
                  const char* name = "function") {
  const char* type = nullptr;
  switch (f.kind()) {
    case FunctionKind::NaturalCubicSpline:
      type = "SimmSpline";
      break;
    case FunctionKind::Linear:
      type = "PiecewiseLinearFunction";
      break;
    case FunctionKind::Step:
      refuse(what +
             " is a step function, which OpenSim's joints and paths have no exact "
             "counterpart for");
  }
  pugi::xml_node function = named_child(parent, type, name);
  add_text(function, "x", numbers(f.x()));
  add_text(function, "y", numbers(f.y()));
}

void add_constant(pugi::xml_node parent, double value) {
  pugi::xml_node function = named_child(parent, "Constant", "function");
  add_text(function, "value", format_number(value));
}

std::string body_path(const Model& model, int segment, int root, bool root_is_ground) {
  if (segment == root && root_is_ground) return "/ground";
  return "/bodyset/" + model.segments[segment].name;
}

// Unit vectors completing `used` to three independent axes (OpenSim wants three
// rotation axes even where a joint turns about fewer).
std::vector<Eigen::Vector3d> completed_axes(std::vector<Eigen::Vector3d> used) {
  const Eigen::Vector3d unit_axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                       Eigen::Vector3d::UnitZ()};
  for (const Eigen::Vector3d& candidate : unit_axes) {
    if (used.size() == 3) break;
    Eigen::MatrixXd m(3, used.size() + 1);
    for (std::size_t i = 0; i < used.size(); ++i) m.col(static_cast<int>(i)) = used[i];
    m.col(static_cast<int>(used.size())) = candidate;
    if (Eigen::FullPivLU<Eigen::MatrixXd>(m).rank() == static_cast<int>(used.size()) + 1) {
      used.push_back(candidate);
    }
  }
  return used;
}

class OsimWriter {
 public:
  explicit OsimWriter(const Model& model) : model_(model), state_(model) {
    root_ = state_.root_segment;
    root_is_ground_ = model.segments[root_].name == "ground";
  }

  void write(std::ostream& out) {
    pugi::xml_document document;
    pugi::xml_node declaration = document.append_child(pugi::node_declaration);
    declaration.append_attribute("version") = "1.0";
    declaration.append_attribute("encoding") = "UTF-8";
    pugi::xml_node root = document.append_child("OpenSimDocument");
    root.append_attribute("Version") = "40000";
    pugi::xml_node m = named_child(root, "Model", model_.name.empty() ? "model" : model_.name);
    add_text(m, "credits", "Exported by ReconSim from a SIMM model");
    add_text(m, "length_units", "meters");
    add_text(m, "force_units", "N");
    pugi::xml_node ground = named_child(m, "Ground", "ground");
    if (root_is_ground_) {
      add_meshes(ground, root_);
      add_wrap_objects(ground, root_);
    }
    bodies_ = m.append_child("BodySet").append_child("objects");
    for (int s = 0; s < static_cast<int>(model_.segments.size()); ++s) {
      if (s == root_ && root_is_ground_) continue;
      add_body(model_.segments[s].name, s);
    }
    joints_ = m.append_child("JointSet").append_child("objects");
    constraints_ = m.append_child("ConstraintSet").append_child("objects");
    if (!root_is_ground_) add_weld_to_ground();
    for (const KinematicStep& step : state_.walk) add_joint(step);
    hold_coordinates_without_joint();
    add_muscles(m.append_child("ForceSet"));
    add_markers(m.append_child("MarkerSet").append_child("objects"));
    document.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  }

 private:
  void add_meshes(pugi::xml_node body, int segment) {
    const Segment& s = model_.segments[segment];
    if (s.bone_files.empty()) return;
    pugi::xml_node geometry = body.append_child("attached_geometry");
    for (std::size_t i = 0; i < s.bone_files.size(); ++i) {
      pugi::xml_node mesh =
          named_child(geometry, "Mesh", s.name + "_geom_" + std::to_string(i + 1));
      add_text(mesh, "socket_frame", "..");
      if (s.bone_scale(i) != Eigen::Vector3d::Ones()) {
        add_text(mesh, "scale_factors", vector_text(s.bone_scale(i)));
      }
      add_text(mesh, "mesh_file", s.bone_files[i]);
    }
  }

  // The segment's wrap objects as OpenSim's WrapObjectSet of its frame (Body or Ground).
  void add_wrap_objects(pugi::xml_node frame, int segment) {
    pugi::xml_node objects;
    for (const WrapObject& wrap : model_.wrap_objects) {
      if (wrap.segment != segment) continue;
      if (!objects)
        objects = named_child(frame, "WrapObjectSet", "wrapobjectset").append_child("objects");
      const char* type = "WrapSphere";
      switch (wrap.shape) {
        case WrapShape::Sphere:
          type = "WrapSphere";
          break;
        case WrapShape::Cylinder:
          type = "WrapCylinder";
          break;
        case WrapShape::Ellipsoid:
          type = "WrapEllipsoid";
          break;
        case WrapShape::Torus:
          type = "WrapTorus";
          break;
      }
      pugi::xml_node node = named_child(objects, type, wrap.name);
      add_text(node, "active", wrap.active ? "true" : "false");
      add_text(node, "xyz_body_rotation", vector_text(wrap.xyz_body_rotation));  // radians
      add_text(node, "translation", vector_text(wrap.translation));
      add_text(node, "quadrant", to_string(wrap.quadrant));
      if (!wrap.visible) add_text(node.append_child("Appearance"), "visible", "false");
      switch (wrap.shape) {
        case WrapShape::Sphere:
          add_text(node, "radius", format_number(wrap.radius));
          break;
        case WrapShape::Cylinder:
          add_text(node, "radius", format_number(wrap.radius));
          add_text(node, "length", format_number(wrap.length));
          break;
        case WrapShape::Ellipsoid:
          add_text(node, "dimensions", vector_text(wrap.dimensions));
          break;
        case WrapShape::Torus:
          add_text(node, "inner_radius", format_number(wrap.inner_radius));
          add_text(node, "outer_radius", format_number(wrap.outer_radius));
          break;
      }
    }
    if (objects) objects.parent().append_child("groups");
  }

  void add_body(const std::string& name, int segment) {
    pugi::xml_node body = named_child(bodies_, "Body", name);
    // The model has no inertial properties (the isometric analysis needs none).
    add_text(body, "mass", "0");
    add_text(body, "mass_center", "0 0 0");
    add_text(body, "inertia", "0 0 0 0 0 0");
    if (segment >= 0) {
      add_meshes(body, segment);
      add_wrap_objects(body, segment);
    }
  }

  void add_weld_to_ground() {
    pugi::xml_node joint =
        named_child(joints_, "CustomJoint", "ground_" + model_.segments[root_].name);
    add_text(joint, "socket_parent_frame", "/ground");
    add_text(joint, "socket_child_frame", "/bodyset/" + model_.segments[root_].name);
    pugi::xml_node transform = joint.append_child("SpatialTransform");
    const char* names[] = {"rotation1",    "rotation2",    "rotation3",
                           "translation1", "translation2", "translation3"};
    for (int k = 0; k < 6; ++k) {
      pugi::xml_node axis = named_child(transform, "TransformAxis", names[k]);
      add_text(axis, "coordinates", "");
      add_text(axis, "axis", vector_text(Eigen::Matrix3d::Identity().col(k % 3)));
      add_constant(axis, 0.0);
    }
  }

  // The coordinate name a joint's TransformAxis uses for coordinate c: c itself in
  // the first joint that uses it, a coupled copy in the others.
  std::string coordinate_for(int c, const std::string& joint_name, pugi::xml_node coordinates) {
    const std::string& name = model_.coordinates[c].name;
    auto owner = owner_.find(c);
    if (owner == owner_.end()) {
      owner_[c] = joint_name;
      add_coordinate(coordinates, name, model_.coordinates[c]);
      return name;
    }
    if (owner->second == joint_name) return name;
    const auto made = made_copies_.find({c, joint_name});
    if (made != made_copies_.end()) return made->second;
    // A name no coordinate of the model (nor an earlier copy) has.
    std::string copy = name + "_in_" + joint_name;
    for (int n = 2; model_.find_coordinate(copy) >= 0 || copies_.count(copy); ++n) {
      copy = name + "_in_" + joint_name + "_" + std::to_string(n);
    }
    made_copies_[{c, joint_name}] = copy;
    if (copies_.insert({copy, c}).second) {
      add_coordinate(coordinates, copy, model_.coordinates[c]);
      pugi::xml_node constraint =
          named_child(constraints_, "CoordinateCouplerConstraint", copy + "_follows_" + name);
      add_text(constraint, "isEnforced", "true");
      add_text(constraint, "independent_coordinate_names", name);
      add_text(constraint, "dependent_coordinate_name", copy);
      pugi::xml_node f = constraint.append_child("coupled_coordinates_function");
      pugi::xml_node line = named_child(f, "LinearFunction", "function");
      add_text(line, "coefficients", "1 0");
    }
    return copy;
  }

  void add_coordinate(pugi::xml_node coordinates, const std::string& name, const Coordinate& c) {
    pugi::xml_node node = named_child(coordinates, "Coordinate", name);
    add_text(node, "default_value", format_number(c.default_value));
    add_text(node, "range", numbers({c.range_min, c.range_max}));
    add_text(node, "clamped", c.clamped ? "true" : "false");
    add_text(node, "locked", c.locked ? "true" : "false");
  }

  // One TransformAxis: a dof of the SIMM joint along or about `axis`.
  void add_axis(pugi::xml_node transform, pugi::xml_node coordinates, const char* name,
                const Eigen::Vector3d& axis, const Joint& joint, const std::string& joint_name,
                int dof) {
    pugi::xml_node node = named_child(transform, "TransformAxis", name);
    const std::string what = "dof " + std::string(dof_name(dof)) + " of joint " + joint.name;
    const std::vector<DofTerm> terms = dof < 0 ? std::vector<DofTerm>{} : joint.dofs[dof].terms;
    if (terms.size() > 1) {
      refuse(what + " is a sum of " + std::to_string(terms.size()) +
             " terms; an OpenSim TransformAxis is one function of one coordinate");
    }
    if (terms.empty() || terms[0].kind == DofTerm::Kind::Constant) {
      add_text(node, "coordinates", "");
      add_text(node, "axis", vector_text(axis));
      add_constant(node, terms.empty() ? 0.0 : terms[0].constant);
      return;
    }
    add_text(node, "coordinates", coordinate_for(terms[0].coordinate, joint_name, coordinates));
    add_text(node, "axis", vector_text(axis));
    add_function(node, model_.functions[terms[0].function].curve, what);
  }

  // A CustomJoint with the given rotations (dof indices, in order) and, when
  // `translate`, the joint's translation.
  // A translation `constant + function` (what the reader makes of a parent offset frame
  // and a translating TransformAxis) goes back to that form: the constants on a
  // PhysicalOffsetFrame of the parent, the functions on the axes.
  void add_custom_joint(const Joint& given, const std::string& name, const std::string& parent,
                        const std::string& child, const std::vector<int>& rotations,
                        bool translate) {
    Joint joint = given;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    for (int k = 0; translate && k < 3; ++k) {
      std::vector<DofTerm>& terms = joint.dofs[kTx + k].terms;
      if (terms.size() == 2 && terms[0].kind == DofTerm::Kind::Constant &&
          terms[1].kind == DofTerm::Kind::Function) {
        offset[k] = terms[0].constant;
        terms.erase(terms.begin());
      }
    }
    pugi::xml_node node = named_child(joints_, "CustomJoint", name);
    if (offset != Eigen::Vector3d::Zero()) {
      const std::string frame = name + "_parent_offset";
      add_text(node, "socket_parent_frame", frame);
      pugi::xml_node offset_frame =
          named_child(node.append_child("frames"), "PhysicalOffsetFrame", frame);
      add_text(offset_frame, "socket_parent", parent);
      add_text(offset_frame, "translation", vector_text(offset));
      add_text(offset_frame, "orientation", "0 0 0");
    } else {
      add_text(node, "socket_parent_frame", parent);
    }
    add_text(node, "socket_child_frame", child);
    pugi::xml_node coordinates = node.append_child("coordinates");
    pugi::xml_node transform = node.append_child("SpatialTransform");
    std::vector<Eigen::Vector3d> axes;
    for (int dof : rotations) axes.push_back(joint.axes[dof - kR1]);
    axes = completed_axes(axes);
    const char* rotation_names[] = {"rotation1", "rotation2", "rotation3"};
    for (int k = 0; k < 3; ++k) {
      const int dof = k < static_cast<int>(rotations.size()) ? rotations[k] : -1;
      add_axis(transform, coordinates, rotation_names[k], axes[k], joint, name, dof);
    }
    const char* translation_names[] = {"translation1", "translation2", "translation3"};
    for (int k = 0; k < 3; ++k) {
      add_axis(transform, coordinates, translation_names[k], Eigen::Matrix3d::Identity().col(k),
               joint, name, translate ? kTx + k : -1);
    }
    if (!coordinates.first_child()) node.remove_child(coordinates);
  }

  void add_joint(const KinematicStep& step) {
    const Joint& joint = model_.joints[step.joint];
    if (step.reversed) {
      refuse("joint " + joint.name + " is listed child first (segments " +
             model_.segments[joint.parent].name + " " + model_.segments[joint.child].name +
             ") relative to the model's tree; OpenSim joints go from parent to child");
    }
    std::vector<int> before, after;
    bool translated = false;
    for (JointStep s : joint.order) {
      if (s == JointStep::Translation) {
        translated = true;
        continue;
      }
      const int dof = kR1 + (static_cast<int>(s) - static_cast<int>(JointStep::Rotation1));
      (translated ? after : before).push_back(dof);
    }
    const std::string parent = body_path(model_, joint.parent, root_, root_is_ground_);
    const std::string child = body_path(model_, joint.child, root_, root_is_ground_);
    if (before.empty()) {
      add_custom_joint(joint, joint.name, parent, child, after, true);
      return;
    }
    // Rotations before the translation turn the axes it moves along: they go first,
    // to a massless body between.
    const std::string between = joint.name + "_frame";
    add_body(between, -1);
    add_custom_joint(joint, joint.name + "_rotation", parent, "/bodyset/" + between, before, false);
    add_custom_joint(joint, joint.name, "/bodyset/" + between, child, after, true);
  }

  // OpenSim's coordinates belong to joints. One that moves no joint (only a path
  // point's range or motion uses it, or nothing: the copy a coupler made) is held by
  // a joint of its own that moves nothing: each TransformAxis uses one such
  // coordinate through a Constant 0.
  void hold_coordinates_without_joint() {
    std::vector<int> free;
    for (int c = 0; c < static_cast<int>(model_.coordinates.size()); ++c) {
      if (!owner_.count(c)) free.push_back(c);
    }
    const char* names[] = {"rotation1",    "rotation2",    "rotation3",
                           "translation1", "translation2", "translation3"};
    for (std::size_t first = 0; first < free.size(); first += 6) {
      const std::string name = "coordinates_" + std::to_string(first / 6 + 1);
      add_body(name, -1);
      pugi::xml_node joint = named_child(joints_, "CustomJoint", name);
      add_text(joint, "socket_parent_frame", "/ground");
      add_text(joint, "socket_child_frame", "/bodyset/" + name);
      pugi::xml_node coordinates = joint.append_child("coordinates");
      pugi::xml_node transform = joint.append_child("SpatialTransform");
      for (int k = 0; k < 6; ++k) {
        pugi::xml_node axis = named_child(transform, "TransformAxis", names[k]);
        const std::size_t i = first + static_cast<std::size_t>(k);
        if (i < free.size()) {
          const int c = free[i];
          owner_[c] = name;
          add_coordinate(coordinates, model_.coordinates[c].name, model_.coordinates[c]);
          add_text(axis, "coordinates", model_.coordinates[c].name);
        } else {
          add_text(axis, "coordinates", "");
        }
        add_text(axis, "axis", vector_text(Eigen::Matrix3d::Identity().col(k % 3)));
        add_constant(axis, 0.0);
      }
    }
  }

  std::string coordinate_name(int c) const { return model_.coordinates[c].name; }

  void add_point(pugi::xml_node set, const Muscle& muscle, std::size_t index) {
    const PathPoint& point = muscle.points[index];
    const std::string name = muscle.name + "-P" + std::to_string(index + 1);
    const std::string frame = body_path(model_, point.segment, root_, root_is_ground_);
    if (point.ranges.size() > 1) {
      refuse("point " + std::to_string(index + 1) + " of muscle " + muscle.name + " has " +
             std::to_string(point.ranges.size()) +
             " coordinate ranges; OpenSim's ConditionalPathPoint has one");
    }
    if (point.is_moving()) {
      if (!point.ranges.empty()) {
        refuse("point " + std::to_string(index + 1) + " of muscle " + muscle.name +
               " both moves and has a range, which OpenSim's path points cannot both do");
      }
      pugi::xml_node node = named_child(set, "MovingPathPoint", name);
      add_text(node, "socket_parent_frame", frame);
      const char* axes[] = {"x", "y", "z"};
      int any_coordinate = -1;
      for (const auto& motion : point.moving) {
        if (motion) any_coordinate = motion->coordinate;
      }
      for (int a = 0; a < 3; ++a) {
        const auto& motion = point.moving[a];
        const int c = motion ? motion->coordinate : any_coordinate;
        add_text(node, (std::string("socket_") + axes[a] + "_coordinate").c_str(),
                 "/jointset/" + owner_.at(c) + "/" + coordinate_name(c));
        pugi::xml_node location = node.append_child((std::string(axes[a]) + "_location").c_str());
        if (motion) {
          add_function(location, model_.functions[motion->function].curve,
                       "the moving point of muscle " + muscle.name, "function");
        } else {
          add_constant(location, point.position[a]);
        }
      }
      return;
    }
    const bool conditional = !point.ranges.empty();
    pugi::xml_node node =
        named_child(set, conditional ? "ConditionalPathPoint" : "PathPoint", name);
    add_text(node, "socket_parent_frame", frame);
    add_text(node, "location", vector_text(point.position));
    if (conditional) {
      const CoordinateRange& r = point.ranges[0];
      add_text(node, "socket_coordinate",
               "/jointset/" + owner_.at(r.coordinate) + "/" + coordinate_name(r.coordinate));
      add_text(node, "range", numbers({r.min, r.max}));
    }
  }

  // A muscle model's properties: its own as elements of the muscle, a curve
  // object's ("Curve.property") inside an element of that curve's class.
  void add_model_properties(pugi::xml_node node, const std::string& muscle,
                            const MuscleModel& model) {
    std::map<std::string, pugi::xml_node> curves;
    for (const auto& [name, value] : model.properties()) {
      const std::size_t dot = name.find('.');
      if (dot == std::string::npos) {
        add_text(node, name.c_str(),
                 name == "ignore_tendon_compliance" ? (value != 0 ? "true" : "false")
                                                    : format_number(value));
        continue;
      }
      const std::string curve = name.substr(0, dot);
      auto it = curves.find(curve);
      if (it == curves.end()) {
        it = curves.emplace(curve, named_child(node, curve.c_str(), muscle + "_" + curve)).first;
      }
      add_text(it->second, name.substr(dot + 1).c_str(), format_number(value));
    }
  }

  // The muscle's wraps, in order: each PathWrap names its object, method and range.
  void add_path_wraps(pugi::xml_node path, const Muscle& muscle) {
    if (muscle.wraps.empty()) return;
    pugi::xml_node set = path.append_child("PathWrapSet");
    pugi::xml_node objects = set.append_child("objects");
    for (std::size_t w = 0; w < muscle.wraps.size(); ++w) {
      const MuscleWrap& wrap = muscle.wraps[w];
      pugi::xml_node node =
          named_child(objects, "PathWrap", muscle.name + "-wrap" + std::to_string(w + 1));
      add_text(node, "wrap_object", model_.wrap_objects[wrap.object].name);
      add_text(node, "method", to_string(wrap.method));
      add_text(node, "range", std::to_string(wrap.first) + " " + std::to_string(wrap.last));
    }
    set.append_child("groups");
  }

  void add_muscles(pugi::xml_node force_set) {
    pugi::xml_node objects = force_set.append_child("objects");
    std::map<std::string, std::vector<std::string>> groups;
    for (int m = 0; m < static_cast<int>(model_.muscles.size()); ++m) {
      const Muscle& muscle = model_.muscles[m];
      // A muscle with a model of its own keeps its class and the model's properties;
      // the others are the Hill model on their curves, as Schutte's.
      const MuscleModel* own = muscle.model.get();
      pugi::xml_node node =
          named_child(objects, own ? own->kind() : "Schutte1993Muscle_Deprecated", muscle.name);
      pugi::xml_node path = named_child(node, "GeometryPath", "path");
      pugi::xml_node set = path.append_child("PathPointSet").append_child("objects");
      for (std::size_t i = 0; i < muscle.points.size(); ++i) add_point(set, muscle, i);
      add_path_wraps(path, muscle);
      add_text(node, "max_isometric_force",
               format_number(model_.parameter(m, MuscleParameter::MaxForce)));
      add_text(node, "optimal_fiber_length",
               format_number(model_.parameter(m, MuscleParameter::OptimalFiberLength)));
      add_text(node, "tendon_slack_length",
               format_number(model_.parameter(m, MuscleParameter::TendonSlackLength)));
      add_text(node, own && !own->uses_curves() ? "pennation_angle_at_optimal" : "pennation_angle",
               format_number(model_.parameter(m, MuscleParameter::PennationAngle)));
      add_text(node, "max_contraction_velocity",
               format_number(model_.parameter(m, MuscleParameter::MaxContractionVelocity)));
      if (own) add_model_properties(node, muscle.name, *own);
      if (own && !own->uses_curves()) {  // its curves are its own, not the file's
        for (const std::string& group : muscle.groups) groups[group].push_back(muscle.name);
        continue;
      }
      const std::pair<MuscleCurve, const char*> curves[] = {
          {MuscleCurve::TendonForceLength, "tendon_force_length_curve"},
          {MuscleCurve::ActiveForceLength, "active_force_length_curve"},
          {MuscleCurve::PassiveForceLength, "passive_force_length_curve"},
          {MuscleCurve::ForceVelocity, "force_velocity_curve"}};
      for (const auto& [curve, element] : curves) {
        if (const ScalarFunction* f = model_.curve(m, curve)) {
          add_function(node.append_child(element), *f,
                       std::string(element) + " of muscle " + muscle.name, "function");
        }
      }
      for (const std::string& group : muscle.groups) groups[group].push_back(muscle.name);
    }
    if (groups.empty()) return;
    pugi::xml_node list = force_set.append_child("groups");
    for (const MuscleGroup& group : model_.groups) {
      pugi::xml_node node = named_child(list, "ObjectGroup", group.name);
      std::string members;
      for (const std::string& name : groups[group.name]) {
        members += (members.empty() ? "" : " ") + name;
      }
      add_text(node, "members", members);
    }
  }

  void add_markers(pugi::xml_node set) {
    for (int s = 0; s < static_cast<int>(model_.segments.size()); ++s) {
      for (const Marker& marker : model_.segments[s].markers) {
        pugi::xml_node node = named_child(set, "Marker", marker.name);
        add_text(node, "socket_parent_frame", body_path(model_, s, root_, root_is_ground_));
        add_text(node, "location", vector_text(marker.position));
        add_text(node, "fixed", marker.fixed ? "true" : "false");
      }
    }
  }

  const Model& model_;
  State state_;
  int root_ = 0;
  bool root_is_ground_ = false;
  pugi::xml_node bodies_, joints_, constraints_;
  std::map<int, std::string> owner_;   // coordinate -> the joint that has it
  std::map<std::string, int> copies_;  // coupled copies made
  std::map<std::pair<int, std::string>, std::string> made_copies_;  // (coordinate, joint)
};

}  // namespace

void write_osim(const Model& model, std::ostream& out) {
  OsimWriter(model).write(out);
}

void export_osim(const Model& model, const std::string& path, bool overwrite) {
  if (!overwrite && std::filesystem::exists(path)) {
    throw std::runtime_error(path + " exists already; not replacing it");
  }
  std::ostringstream text;
  write_osim(model, text);
  write_file_atomically(path, text.str());
}

}  // namespace reconsim
