#include "reconsim/io/OsimReader.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

#include "reconsim/io/OsimFrames.h"
#include "reconsim/io/OsimFunctions.h"
#include "reconsim/io/OsimMuscleCurves.h"
#include "reconsim/io/OsimXml.h"
#include "reconsim/io/ParseError.h"
#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {

namespace fs = std::filesystem;
using osim::Document;

namespace {

bool is_element(const pugi::xml_node& n) {
  return n.type() == pugi::node_element;
}
bool named(const pugi::xml_node& n, const char* name) {
  return std::strcmp(n.name(), name) == 0;
}
bool in_list(const char* name, std::initializer_list<const char*> list) {
  for (const char* s : list) {
    if (std::strcmp(name, s) == 0) return true;
  }
  return false;
}

// The element children of a set's <objects> (BodySet, JointSet, ForceSet, ...).
std::vector<pugi::xml_node> objects_of(const pugi::xml_node& set) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node n : set.child("objects").children()) {
    if (is_element(n)) out.push_back(n);
  }
  return out;
}

const char* const kMuscleTypes[] = {"Thelen2003Muscle",  "Millard2012EquilibriumMuscle",
                                    "Schutte1993Muscle", "Schutte1993Muscle_Deprecated",
                                    "Delp1990Muscle",    "Delp1990Muscle_Deprecated"};

bool is_muscle_type(const char* name) {
  for (const char* t : kMuscleTypes) {
    if (std::strcmp(name, t) == 0) return true;
  }
  return false;
}

// A frame a joint hangs from or holds: a body's frame, offset by a fixed transform.
struct FrameRef {
  int segment = -1;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();
  bool is_body_frame() const { return translation.isZero(0.0) && orientation.isZero(0.0); }
};

// One of the six axes of a spatial transform.
struct AxisSpec {
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  int coordinate = -1;      // -1: none (the function must be constant)
  pugi::xml_node function;  // null: the identity of `coordinate` (or zero without one)
  pugi::xml_node where;
};

class Reader {
 public:
  explicit Reader(const std::string& path) : doc_(path), path_(path) {}

  OsimImport read() {
    const pugi::xml_node root = doc_.xml().child("OpenSimDocument");
    if (!root) doc_.fail(doc_.xml().first_child(), "not an OpenSim model: no <OpenSimDocument>");
    out_.version = root.attribute("Version").as_int(0);
    model_node_ = root.child("Model");
    if (!model_node_) doc_.fail(root, "<OpenSimDocument> holds no <Model>");
    for (pugi::xml_node n : root.children()) {
      if (is_element(n) && !named(n, "Model")) warn_unknown(n, "OpenSimDocument");
    }

    Model& m = model();
    m.name = model_node_.attribute("name").as_string();
    m.folder = fs::absolute(fs::path(path_).parent_path()).lexically_normal().string();
    out_.loaded.joint_file = path_;
    out_.loaded.dialect = Dialect::Simm;

    read_model_units();
    read_bodies();
    collect_joints();
    read_coordinates();
    build_joints();
    check_connected();
    read_markers();
    read_forces();
    read_other_sets();
    find_meshes();
    resolve_path_wraps();
    m.rebuild_groups();

    out_.loaded.warnings = std::move(doc_.warnings());
    return std::move(out_);
  }

 private:
  Model& model() { return out_.loaded.model; }

  void warn_unknown(const pugi::xml_node& n, const std::string& context) {
    doc_.warn(n, "<" + std::string(n.name()) + "> in " + context +
                     " is not understood by ReconSim; ignored");
  }

  // --- the model's own elements ----------------------------------------------------

  void read_model_units() {
    Model& m = model();
    const std::string length = Document::child_text(model_node_, "length_units");
    if (!length.empty() && length != "meters" && length != "m") {
      doc_.fail(model_node_.child("length_units"),
                "length units '" + length + "' are not supported (only meters)");
    }
    const std::string force = Document::child_text(model_node_, "force_units");
    if (!force.empty() && force != "N" && force != "newtons") {
      doc_.fail(model_node_.child("force_units"),
                "force units '" + force + "' are not supported (only N)");
    }
    m.length_units = "meters";
    m.force_units = "newtons";
    for (pugi::xml_node n : model_node_.children()) {
      if (!is_element(n)) continue;
      if (in_list(n.name(), {"credits", "publications", "length_units", "force_units", "gravity",
                             "defaults", "Ground", "BodySet", "JointSet", "ForceSet", "MarkerSet",
                             "ConstraintSet", "ContactGeometrySet", "ControllerSet", "ComponentSet",
                             "ProbeSet", "assembly_accuracy", "validationLog"})) {
        continue;
      }
      warn_unknown(n, "Model");
    }
  }

  int add_segment(const std::string& name, const pugi::xml_node& where) {
    Model& m = model();
    if (m.find_segment(name) >= 0) doc_.fail(where, "a second body named '" + name + "'");
    m.segments.push_back(Segment{name, {}, {}});
    segment_nodes_.push_back(where);
    return static_cast<int>(m.segments.size()) - 1;
  }

  // A name for a made segment or joint that no body or joint of the file has.
  std::string unique_name(const std::string& base, bool segment) {
    std::string name = base;
    for (int i = 2;; ++i) {
      const bool taken = segment ? model().find_segment(name) >= 0 || body_names_.count(name)
                                 : model().find_joint(name) >= 0 || joint_names_.count(name);
      if (!taken) return name;
      name = base + "_" + std::to_string(i);
    }
  }

  void read_bodies() {
    // Ground first: it is the root of the walk.
    const pugi::xml_node ground = model_node_.child("Ground");
    std::vector<pugi::xml_node> bodies = objects_of(model_node_.child("BodySet"));
    for (const pugi::xml_node& b : bodies) body_names_.insert(b.attribute("name").as_string());
    if (ground) {
      add_segment("ground", ground);
      ground_name_ = ground.attribute("name").as_string("ground");
      read_body_contents(ground, 0);
    } else {
      // 3.x: a body named "ground" in the BodySet.
      bool found = false;
      for (const pugi::xml_node& b : bodies) {
        if (std::string(b.attribute("name").as_string()) == "ground") found = true;
      }
      if (!found) doc_.fail(model_node_, "the model has no <Ground> and no body named 'ground'");
      add_segment("ground", model_node_);
      ground_name_ = "ground";
    }
    for (const pugi::xml_node& b : bodies) {
      if (!named(b, "Body")) {
        doc_.warn(b, "<" + std::string(b.name()) + "> in BodySet is not a Body; ignored");
        continue;
      }
      const std::string name = b.attribute("name").as_string();
      if (name.empty()) doc_.fail(b, "a Body without a name");
      int segment = 0;
      if (name == "ground") {
        segment_nodes_[0] = b;
      } else {
        segment = add_segment(name, b);
      }
      read_body_contents(b, segment);
    }
  }

  void read_body_contents(const pugi::xml_node& body, int segment) {
    for (pugi::xml_node n : body.children()) {
      if (!is_element(n)) continue;
      if (in_list(n.name(),
                  {"mass", "mass_center", "inertia", "inertia_xx", "inertia_yy", "inertia_zz",
                   "inertia_xy", "inertia_xz", "inertia_yz", "FrameGeometry", "Joint"})) {
        continue;
      }
      if (named(n, "attached_geometry")) {
        read_attached_geometry(n, segment);
      } else if (named(n, "VisibleObject")) {
        read_visible_object(n, segment);
      } else if (named(n, "WrapObjectSet")) {
        read_wrap_objects(n, segment);
      } else if (named(n, "components")) {
        for (pugi::xml_node c : n.children()) {
          if (is_element(c)) warn_unknown(c, "the components of body " + body_name(segment));
        }
      } else {
        warn_unknown(n, "body " + body_name(segment));
      }
    }
  }

  std::string body_name(int segment) { return model().segments[segment].name; }

  void add_mesh(const pugi::xml_node& where, int segment, const std::string& file,
                const Eigen::Vector3d& scale) {
    if (file.empty()) return;
    Segment& s = model().segments[segment];
    // Segment::bone_scales stays empty until a bone is scaled, then one per bone.
    const bool scaled = scale != Eigen::Vector3d::Ones() || !s.bone_scales.empty();
    if (scaled) s.bone_scales.resize(s.bone_files.size(), Eigen::Vector3d::Ones());
    s.bone_files.push_back(file);
    if (scaled) s.bone_scales.push_back(scale);
    mesh_nodes_.push_back({where, file});
  }

  // A mesh's scale_factors (three numbers, none of them 0), or 1 1 1 when it has none.
  Eigen::Vector3d mesh_scale(const pugi::xml_node& n, const std::string& file) {
    const std::vector<double> s = doc_.child_numbers(n, "scale_factors", 0);
    if (s.empty()) return Eigen::Vector3d::Ones();
    if (s.size() != 3) {
      doc_.fail(n.child("scale_factors"), "mesh " + file +
                                              ": <scale_factors> needs three numbers, not " +
                                              std::to_string(s.size()));
    }
    for (double v : s) {
      if (v == 0.0) {
        doc_.fail(n.child("scale_factors"),
                  "mesh " + file + ": a scale factor of 0 would flatten the bone");
      }
    }
    return Eigen::Vector3d(s[0], s[1], s[2]);
  }

  void read_attached_geometry(const pugi::xml_node& set, int segment) {
    for (pugi::xml_node g : set.children()) {
      if (!is_element(g)) continue;
      if (named(g, "Mesh")) {
        const std::string file = Document::child_text(g, "mesh_file");
        add_mesh(g, segment, file, mesh_scale(g, file));
      } else {
        doc_.warn(g, "<" + std::string(g.name()) + "> geometry of body " + body_name(segment) +
                         " is not imported (only meshes are)");
      }
    }
  }

  // 3.x: the VisibleObject's scale_factors scale all its geometry, each
  // DisplayGeometry's its own file on top of that.
  void read_visible_object(const pugi::xml_node& visible, int segment) {
    const Eigen::Vector3d all = mesh_scale(visible, "of body " + body_name(segment));
    for (const std::string& file : Document::words(visible.child("geometry_files"))) {
      add_mesh(visible.child("geometry_files"), segment, file, all);
    }
    for (pugi::xml_node g : visible.child("GeometrySet").child("objects").children()) {
      if (!is_element(g)) continue;
      const std::string file = Document::child_text(g, "geometry_file");
      const Eigen::Vector3d scale = all.cwiseProduct(mesh_scale(g, file));
      const std::vector<double> t = doc_.child_numbers(g, "transform", 0);
      for (double v : t) {
        if (v != 0.0) {
          doc_.warn(g, "mesh " + file + ": its transform in the body is not applied");
          break;
        }
      }
      add_mesh(g, segment, file, scale);
    }
  }

  // WrapSphere, WrapCylinder, WrapEllipsoid and WrapTorus of a body, with OpenSim's
  // defaults for what the file leaves out. Sizes are checked as SIMM's are.
  void read_wrap_objects(const pugi::xml_node& set, int segment) {
    static const std::pair<const char*, WrapShape> kinds[] = {
        {"WrapSphere", WrapShape::Sphere},
        {"WrapCylinder", WrapShape::Cylinder},
        {"WrapEllipsoid", WrapShape::Ellipsoid},
        {"WrapTorus", WrapShape::Torus}};
    for (const pugi::xml_node& w : objects_of(set)) {
      WrapObject wrap;
      wrap.name = w.attribute("name").as_string();
      const std::string what = std::string(w.name()) + " " + wrap.name;
      bool known_kind = false;
      for (const auto& [element, shape] : kinds) {
        if (named(w, element)) {
          wrap.shape = shape;
          known_kind = true;
        }
      }
      if (!known_kind) {
        doc_.fail(w, "wrap object " + wrap.name + ": <" + w.name() +
                         "> is not a wrap type (WrapSphere, WrapCylinder, WrapEllipsoid or "
                         "WrapTorus)");
      }
      if (wrap.name.empty()) doc_.fail(w, std::string("a <") + w.name() + "> without a name");
      if (model().find_wrap_object(wrap.name) >= 0) {
        doc_.fail(w, "a second wrap object named " + wrap.name);
      }
      wrap.segment = segment;
      wrap.active = doc_.child_flag(w, "active", true);
      const std::string quadrant = Document::child_text(w, "quadrant");
      if (!quadrant.empty() && !parse_wrap_quadrant(quadrant, wrap.quadrant)) {
        doc_.fail(w.child("quadrant"), what + ": quadrant \"" + quadrant +
                                           "\" is not one of all, x, +x, -x, y, +y, -y, z, +z, -z");
      }
      std::vector<double> v = doc_.child_numbers(w, "translation", 0);
      if (!v.empty()) wrap.translation = vector_of_three(w, "translation", v, what);
      v = doc_.child_numbers(w, "xyz_body_rotation", 0);
      if (!v.empty()) wrap.xyz_body_rotation = vector_of_three(w, "xyz_body_rotation", v, what);
      std::set<std::string> known = {"active", "quadrant", "translation", "xyz_body_rotation",
                                     "display_preference", "color", "VisibleObject",
                                     "Appearance", "FrameGeometry"};
      switch (wrap.shape) {
        case WrapShape::Sphere:
          wrap.radius = doc_.child_number(w, "radius", 0.05);
          known.insert("radius");
          break;
        case WrapShape::Cylinder:
          wrap.radius = doc_.child_number(w, "radius", 1.0);
          wrap.length = doc_.child_number(w, "length", 1.0);
          known.insert({"radius", "length"});
          break;
        case WrapShape::Ellipsoid:
          v = doc_.child_numbers(w, "dimensions", 0);
          wrap.dimensions = v.empty() ? Eigen::Vector3d::Constant(-1.0)
                                      : vector_of_three(w, "dimensions", v, what);
          known.insert("dimensions");
          break;
        case WrapShape::Torus:
          wrap.inner_radius = doc_.child_number(w, "inner_radius", 0.01);
          wrap.outer_radius = doc_.child_number(w, "outer_radius", 0.05);
          known.insert({"inner_radius", "outer_radius"});
          break;
      }
      const std::string problem = wrap_object_problem(wrap);
      if (!problem.empty()) doc_.fail(w, what + ": " + problem);
      for (pugi::xml_node p : w.children()) {
        if (is_element(p) && !known.count(p.name())) warn_unknown(p, what);
      }
      model().wrap_objects.push_back(std::move(wrap));
    }
  }

  Eigen::Vector3d vector_of_three(const pugi::xml_node& owner, const char* element,
                                  const std::vector<double>& v, const std::string& what) {
    if (v.size() != 3) {
      doc_.fail(owner.child(element),
                what + ": <" + element + "> needs three numbers, not " + std::to_string(v.size()));
    }
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  // A muscle's PathWrapSet: each PathWrap names a wrap object of any body (resolved
  // after every body is read), an ellipsoid method and a 1-based range of path points.
  void read_path_wraps(const pugi::xml_node& set, const std::string& muscle_name, int muscle) {
    for (const pugi::xml_node& w : objects_of(set)) {
      PendingPathWrap pending;
      pending.node = w;
      pending.muscle = muscle;
      pending.object = Document::child_text(w, "wrap_object");
      const std::string method = Document::child_text(w, "method");
      if (!method.empty() && !parse_wrap_method(method, pending.wrap.method)) {
        doc_.fail(w.child("method"), "muscle " + muscle_name + ", PathWrap " +
                                         w.attribute("name").as_string() + ": method \"" + method +
                                         "\" is not hybrid, midpoint or axial");
      }
      const std::vector<double> r = doc_.child_numbers(w, "range", 0);
      if (!r.empty()) {
        if (r.size() != 2) doc_.fail(w.child("range"), "a PathWrap's <range> needs two numbers");
        pending.wrap.first = static_cast<int>(r[0]);
        pending.wrap.last = static_cast<int>(r[1]);
      }
      pending_path_wraps_.push_back(pending);
    }
  }

  void resolve_path_wraps() {
    for (PendingPathWrap& p : pending_path_wraps_) {
      Muscle& muscle = model().muscles[p.muscle];
      const int object = model().find_wrap_object(p.object);
      if (object < 0) {
        doc_.fail(p.node.child("wrap_object") ? p.node.child("wrap_object") : p.node,
                  "muscle " + muscle.name + " wraps over \"" + p.object +
                      "\", which is not a wrap object of any body");
      }
      p.wrap.object = object;
      const int points = static_cast<int>(muscle.points.size());
      if (p.wrap.first > points || p.wrap.last > points) {
        doc_.fail(p.node.child("range"), "muscle " + muscle.name + ": the range of its wrap over " +
                                             p.object + " names a path point past its " +
                                             std::to_string(points));
      }
      muscle.wraps.push_back(p.wrap);
    }
  }

  // Meshes are found beside the model, in its Geometry folder, or in a shared
  // geometry folder beside the models' folder; a missing one is reported.
  void find_meshes() {
    Model& m = model();
    static const char* const folders[] = {"", "Geometry", "../Geometry", "../opensim-geometry"};
    std::string chosen;
    bool any_found = false;
    for (const auto& [node, file] : mesh_nodes_) {
      bool found = false;
      for (const char* folder : folders) {
        std::error_code error;
        if (fs::is_regular_file(fs::path(m.folder) / folder / file, error)) {
          if (!any_found) chosen = folder;
          any_found = found = true;
          break;
        }
      }
      if (!found)
        doc_.warn(node, "mesh file " + file +
                            " not found in the model's folder, its "
                            "Geometry folder or ../opensim-geometry; the bone will not "
                            "be drawn");
    }
    m.bone_path = chosen;
  }

  // --- joints -------------------------------------------------------------------

  struct JointSpec {
    pugi::xml_node node;
    std::string name;
    std::string type;
    std::vector<pugi::xml_node> coordinates;  // <Coordinate> elements
    int child_body_3x = -1;                   // 3.x: the body holding the joint
  };

  void collect_joints() {
    const pugi::xml_node joint_set = model_node_.child("JointSet");
    if (joint_set) {
      for (const pugi::xml_node& j : objects_of(joint_set)) add_joint_spec(j, -1);
    }
    // 3.x: each body holds the joint to its parent.
    for (const pugi::xml_node& b : objects_of(model_node_.child("BodySet"))) {
      for (pugi::xml_node j : b.child("Joint").children()) {
        if (!is_element(j)) continue;
        add_joint_spec(j, model().find_segment(b.attribute("name").as_string()));
      }
    }
  }

  void add_joint_spec(const pugi::xml_node& j, int child_body) {
    JointSpec spec;
    spec.node = j;
    spec.name = j.attribute("name").as_string();
    spec.type = j.name();
    spec.child_body_3x = child_body;
    if (spec.name.empty()) doc_.fail(j, "a " + spec.type + " without a name");
    if (!joint_names_.insert(spec.name).second) {
      doc_.fail(j, "a second joint named '" + spec.name + "'");
    }
    // 4.x: <coordinates><Coordinate/>...; 3.x: <CoordinateSet><objects><Coordinate/>...
    for (pugi::xml_node c : j.child("coordinates").children("Coordinate")) {
      spec.coordinates.push_back(c);
    }
    for (const pugi::xml_node& c : objects_of(j.child("CoordinateSet"))) {
      spec.coordinates.push_back(c);
    }
    joints_.push_back(spec);
  }

  void read_coordinates() {
    Model& m = model();
    for (const JointSpec& spec : joints_) {
      for (const pugi::xml_node& c : spec.coordinates) {
        Coordinate coordinate;
        coordinate.name = c.attribute("name").as_string();
        if (coordinate.name.empty()) doc_.fail(c, "a Coordinate without a name");
        if (m.find_coordinate(coordinate.name) >= 0) {
          doc_.fail(c, "a second coordinate named '" + coordinate.name + "'");
        }
        const std::vector<double> range = doc_.child_numbers(c, "range", 0);
        if (!range.empty()) {
          if (range.size() != 2) doc_.fail(c.child("range"), "<range> needs two numbers");
          if (range[0] > range[1]) {
            doc_.fail(c.child("range"), "coordinate " + coordinate.name +
                                            ": the range's minimum is above its maximum");
          }
          coordinate.range_min = range[0];
          coordinate.range_max = range[1];
        }
        coordinate.default_value = doc_.child_number(c, "default_value", 0.0);
        coordinate.clamped = doc_.child_flag(c, "clamped", false);
        coordinate.locked = doc_.child_flag(c, "locked", false);
        const std::string motion = Document::child_text(c, "motion_type");
        if (motion == "translational") {
          coordinate.kind = CoordinateKind::Translational;
        } else if (!motion.empty() && motion != "rotational") {
          doc_.warn(c.child("motion_type"), "coordinate " + coordinate.name + ": motion type '" +
                                                motion + "' read as rotational");
        }
        if (!motion.empty()) explicit_motion_.insert(static_cast<int>(m.coordinates.size()));
        for (pugi::xml_node p : c.children()) {
          if (!is_element(p)) continue;
          if (in_list(p.name(), {"range", "default_value", "default_speed_value", "clamped",
                                 "locked", "motion_type", "is_free_to_satisfy_constraints"})) {
            continue;
          }
          if (named(p, "prescribed_function") || named(p, "prescribed")) {
            if (p.first_child() && !named(p, "prescribed")) {
              doc_.warn(p,
                        "coordinate " + coordinate.name + ": its prescribed function is not used");
            }
            continue;
          }
          warn_unknown(p, "coordinate " + coordinate.name);
        }
        m.coordinates.push_back(coordinate);
      }
    }
  }

  int coordinate_named(const pugi::xml_node& where, const std::string& name,
                       const std::string& what) {
    const int c = model().find_coordinate(name);
    if (c < 0) doc_.fail(where, what + ": no coordinate named '" + name + "'");
    return c;
  }

  // The frame `socket` names, seen from joint `spec`: one of the joint's own
  // PhysicalOffsetFrames, or a body (or ground) directly.
  FrameRef resolve_frame(const JointSpec& spec, const pugi::xml_node& socket, int depth = 0) {
    const std::string path = Document::text(socket);
    if (path.empty())
      doc_.fail(socket, "joint " + spec.name + ": <" + socket.name() + "> is empty");
    const std::string name = Document::last_component(path);
    for (pugi::xml_node f : spec.node.child("frames").children()) {
      if (!is_element(f) || name != f.attribute("name").as_string()) continue;
      if (!named(f, "PhysicalOffsetFrame")) {
        doc_.fail(f, "joint " + spec.name + ": frame type <" + f.name() + "> is not supported");
      }
      const pugi::xml_node parent = f.child("socket_parent");
      if (!parent)
        doc_.fail(f, "joint " + spec.name + ": frame " + name + " has no <socket_parent>");
      if (depth > 8)
        doc_.fail(f, "joint " + spec.name + ": frames offset from each other in a loop");
      FrameRef base = resolve_frame(spec, parent, depth + 1);
      const std::vector<double> t = doc_.child_numbers(f, "translation", 0);
      const std::vector<double> o = doc_.child_numbers(f, "orientation", 0);
      if (!t.empty() && t.size() != 3) doc_.fail(f, "<translation> needs three numbers");
      if (!o.empty() && o.size() != 3) doc_.fail(f, "<orientation> needs three numbers");
      const Eigen::Vector3d tv =
          t.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(t[0], t[1], t[2]);
      const Eigen::Vector3d ov =
          o.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(o[0], o[1], o[2]);
      if (base.is_body_frame()) {
        base.translation = tv;
        base.orientation = ov;
      } else {
        // An offset of an offset: compose, and express the result by its angles.
        const RigidTransform x = osim::frame_transform(base.translation, base.orientation) *
                                 osim::frame_transform(tv, ov);
        base.translation = x.translation;
        base.orientation = osim::xyz_angles(x.rotation);
      }
      return base;
    }
    FrameRef body;
    body.segment = segment_of_body(name);
    if (body.segment < 0) {
      doc_.fail(socket, "joint " + spec.name + ": <" + socket.name() + "> '" + path +
                            "' names no frame of the joint and no body");
    }
    return body;
  }

  int segment_of_body(const std::string& name) {
    if (name == ground_name_ || name == "ground") return 0;
    if (!body_names_.count(name)) return -1;
    return model().find_segment(name);
  }

  Eigen::Vector3d vector3(const pugi::xml_node& holder, const char* name, bool required) {
    const std::vector<double> v = doc_.child_numbers(holder, name, required ? 3 : 0);
    if (v.empty()) return Eigen::Vector3d::Zero();
    if (v.size() != 3)
      doc_.fail(holder.child(name), std::string("<") + name + "> needs three numbers");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  // The six axes of a joint (rotation1..3, translation1..3).
  std::array<AxisSpec, 6> joint_axes(const JointSpec& spec, std::vector<int>& coords) {
    std::array<AxisSpec, 6> axes;
    for (int i = 0; i < 6; ++i) {
      axes[i].axis = Eigen::Vector3d::Unit(i % 3);
      axes[i].where = spec.node;
    }
    auto need = [&](std::size_t n) {
      if (coords.size() != n) {
        doc_.fail(spec.node, spec.type + " " + spec.name + " needs " + std::to_string(n) +
                                 " coordinates; found " + std::to_string(coords.size()));
      }
    };
    const std::string& t = spec.type;
    if (t == "CustomJoint") {
      const pugi::xml_node st = spec.node.child("SpatialTransform");
      if (!st) doc_.fail(spec.node, "CustomJoint " + spec.name + " has no <SpatialTransform>");
      static const char* const names[] = {"rotation1",    "rotation2",    "rotation3",
                                          "translation1", "translation2", "translation3"};
      for (pugi::xml_node ta : st.children()) {
        if (!is_element(ta)) continue;
        int index = -1;
        for (int i = 0; i < 6; ++i) {
          if (named(ta, "TransformAxis") &&
              std::strcmp(ta.attribute("name").as_string(), names[i]) == 0) {
            index = i;
          }
        }
        if (index < 0) {
          warn_unknown(ta, "the SpatialTransform of " + spec.name);
          continue;
        }
        AxisSpec& a = axes[index];
        a.where = ta;
        a.axis = vector3(ta, "axis", true);
        const std::vector<std::string> names_used = Document::words(ta.child("coordinates"));
        if (names_used.size() > 1) {
          doc_.fail(ta, "joint " + spec.name + ", " + names[index] +
                            ": a function of several coordinates cannot be expressed");
        }
        if (names_used.size() == 1) {
          a.coordinate = coordinate_named(ta, names_used[0], "joint " + spec.name);
        }
        a.function = osim::function_child(ta);
        if (!a.function)
          doc_.fail(ta, "joint " + spec.name + ", " + names[index] + " has no function");
        for (pugi::xml_node p : ta.children()) {
          if (!is_element(p) || named(p, "axis") || named(p, "coordinates") ||
              named(p, "function") || osim::is_function_element(p)) {
            continue;
          }
          warn_unknown(p, "joint " + spec.name + ", " + names[index]);
        }
      }
    } else if (t == "WeldJoint") {
      need(0);
    } else if (t == "PinJoint") {
      need(1);
      axes[0].axis = Eigen::Vector3d::UnitZ();
      axes[0].coordinate = coords[0];
    } else if (t == "SliderJoint") {
      need(1);
      axes[3].coordinate = coords[0];
    } else if (t == "BallJoint" || t == "GimbalJoint") {
      need(3);
      for (int i = 0; i < 3; ++i) axes[i].coordinate = coords[i];
    } else if (t == "UniversalJoint") {
      need(2);
      for (int i = 0; i < 2; ++i) axes[i].coordinate = coords[i];
    } else if (t == "FreeJoint") {
      need(6);
      for (int i = 0; i < 6; ++i) axes[i].coordinate = coords[i];
    } else if (t == "PlanarJoint") {
      need(3);
      axes[0].axis = Eigen::Vector3d::UnitZ();
      axes[0].coordinate = coords[0];
      axes[3].coordinate = coords[1];
      axes[4].coordinate = coords[2];
    } else {
      doc_.fail(spec.node, "joint " + spec.name + ": joint type <" + t +
                               "> cannot be expressed as a SIMM joint");
    }
    return axes;
  }

  osim::Function axis_function(const JointSpec& spec, const AxisSpec& a, int index) {
    static const char* const names[] = {"rotation1",    "rotation2",    "rotation3",
                                        "translation1", "translation2", "translation3"};
    const std::string what = "joint " + spec.name + ", " + names[index];
    const Coordinate* c = a.coordinate >= 0 ? &model().coordinates[a.coordinate] : nullptr;
    osim::Function f;
    if (!a.function) {
      if (c) {  // a built-in joint type's axis: the coordinate itself
        const double x0 = c->range_min < c->range_max ? c->range_min : 0.0;
        const double x1 = c->range_min < c->range_max ? c->range_max : 1.0;
        f.curve = ScalarFunction(FunctionKind::Linear, {x0, x1}, {x0, x1});
      }
      return f;
    }
    f = osim::read_function(doc_, a.function, c ? c->range_min : 0.0, c ? c->range_max : 0.0, what);
    if (!c && !f.is_constant()) {
      doc_.fail(a.where, what + ": a varying function needs a coordinate");
    }
    return f;
  }

  int add_function(const ScalarFunction& curve) {
    Model& m = model();
    m.functions.push_back(KinematicFunction{"f" + std::to_string(m.functions.size() + 1), curve});
    return static_cast<int>(m.functions.size()) - 1;
  }

  int add_joint(const std::string& name, int parent, int child) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.child = child;
    model().joints.push_back(j);
    child_joint_count_[child] += 1;
    return static_cast<int>(model().joints.size()) - 1;
  }

  void build_joints() {
    child_joint_count_.assign(model().segments.size(), 0);
    // 4.x has no motion_type: a coordinate is translational when only translations use
    // it (a knee's translations are functions of its rotational angle).
    std::vector<std::array<AxisSpec, 6>> all_axes;
    std::set<int> rotating, translating;
    for (const JointSpec& spec : joints_) {
      std::vector<int> coords;
      for (const pugi::xml_node& c : spec.coordinates) {
        coords.push_back(model().find_coordinate(c.attribute("name").as_string()));
      }
      all_axes.push_back(joint_axes(spec, coords));
      for (int i = 0; i < 6; ++i) {
        const int c = all_axes.back()[i].coordinate;
        if (c >= 0) (i < 3 ? rotating : translating).insert(c);
      }
    }
    for (int c : translating) {
      if (!rotating.count(c) && !explicit_motion_.count(c)) {
        model().coordinates[c].kind = CoordinateKind::Translational;
      }
    }
    for (std::size_t k = 0; k < joints_.size(); ++k) build_joint(joints_[k], all_axes[k]);
  }

  void build_joint(const JointSpec& spec, const std::array<AxisSpec, 6>& axes) {
    FrameRef parent, child;
    if (spec.child_body_3x >= 0) {
      if (doc_.child_flag(spec.node, "reverse", false)) {
        doc_.fail(spec.node.child("reverse"),
                  "joint " + spec.name + ": reversed joints are not supported");
      }
      const pugi::xml_node pb = spec.node.child("parent_body");
      if (!pb) doc_.fail(spec.node, "joint " + spec.name + " has no <parent_body>");
      parent.segment = segment_of_body(Document::text(pb));
      if (parent.segment < 0) {
        doc_.fail(pb, "joint " + spec.name + ": parent body '" + Document::text(pb) +
                          "' is not a body of the model");
      }
      parent.translation = vector3(spec.node, "location_in_parent", false);
      parent.orientation = vector3(spec.node, "orientation_in_parent", false);
      child.segment = spec.child_body_3x;
      child.translation = vector3(spec.node, "location", false);
      child.orientation = vector3(spec.node, "orientation", false);
    } else {
      const pugi::xml_node ps = spec.node.child("socket_parent_frame");
      const pugi::xml_node cs = spec.node.child("socket_child_frame");
      if (!ps) doc_.fail(spec.node, "joint " + spec.name + " has no <socket_parent_frame>");
      if (!cs) doc_.fail(spec.node, "joint " + spec.name + " has no <socket_child_frame>");
      parent = resolve_frame(spec, ps);
      child = resolve_frame(spec, cs);
    }
    if (child.segment == 0) {
      doc_.fail(spec.node, "joint " + spec.name + ": ground cannot be a joint's child");
    }
    if (child.segment == parent.segment) {
      doc_.fail(spec.node, "joint " + spec.name + ": the parent and the child are the same body");
    }
    warn_unknown_joint_children(spec);

    // The joint's own transform: constants and functions per axis.
    std::array<osim::Function, 6> functions;
    bool varies = false;
    for (int i = 0; i < 6; ++i) {
      functions[i] = axis_function(spec, axes[i], i);
      if (!functions[i].is_constant()) varies = true;
      if (axes[i].axis.norm() == 0.0 &&
          (!functions[i].is_constant() || functions[i].constant != 0.0)) {
        doc_.fail(axes[i].where, "joint " + spec.name + ": an axis of zero length");
      }
    }
    std::array<Eigen::Vector3d, 6> unit;
    for (int i = 0; i < 6; ++i) {
      const double n = axes[i].axis.norm();
      unit[i] = n > 0.0 ? Eigen::Vector3d(axes[i].axis / n) : Eigen::Vector3d::UnitX();
    }

    if (!varies) {
      // A fixed joint: one joint of constants for parent frame * J * child frame^-1.
      Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int i = 0; i < 3; ++i) {
        r = r * Eigen::AngleAxisd(functions[i].constant, unit[i]).toRotationMatrix();
        p += functions[3 + i].constant * unit[3 + i];
      }
      const RigidTransform x =
          osim::frame_transform(parent.translation, parent.orientation) * RigidTransform{r, p} *
          osim::frame_transform(child.translation, child.orientation).inverse();
      const int j = add_joint(spec.name, parent.segment, child.segment);
      osim::set_constant_joint(model().joints[j], x.translation, osim::xyz_angles(x.rotation));
      return;
    }

    int from = parent.segment;
    Eigen::Vector3d folded = Eigen::Vector3d::Zero();
    if (parent.orientation.isZero(0.0)) {
      folded = parent.translation;
    } else {
      const std::string name = unique_name(spec.name + "_parent_offset", true);
      const int s = add_segment(name, spec.node);
      child_joint_count_.push_back(0);
      const int j = add_joint(unique_name(spec.name + "_parent_offset", false), from, s);
      osim::set_constant_joint(model().joints[j], parent.translation, parent.orientation);
      from = s;
    }
    int to = child.segment;
    int child_offset_segment = -1;
    if (!child.is_body_frame()) {
      child_offset_segment = add_segment(unique_name(spec.name + "_child_offset", true), spec.node);
      child_joint_count_.push_back(0);
      to = child_offset_segment;
    }

    const int j = add_joint(spec.name, from, to);
    Joint& joint = model().joints[j];
    joint.order = {JointStep::Translation, JointStep::Rotation1, JointStep::Rotation2,
                   JointStep::Rotation3};
    for (int i = 0; i < 3; ++i) {
      joint.axes[i] = unit[i];
      joint.dofs[kR1 + i] = dof_of(functions[i], axes[i].coordinate, 1.0);
    }
    // Translations along arbitrary axes: each axis adds its function, scaled by each
    // component, to tx, ty and tz.
    for (int k = 0; k < 3; ++k) {
      double constant = folded[k];
      Dof dof;
      for (int i = 3; i < 6; ++i) {
        const double component = unit[i][k];
        if (component == 0.0) continue;
        if (functions[i].is_constant()) {
          constant += component * functions[i].constant;
        } else {
          Dof part = dof_of(functions[i], axes[i].coordinate, component);
          dof.terms.insert(dof.terms.end(), part.terms.begin(), part.terms.end());
        }
      }
      if (constant != 0.0 || dof.terms.empty()) {
        dof.terms.insert(dof.terms.begin(), DofTerm::make_constant(constant));
      }
      model().joints[j].dofs[kTx + k] = dof;
    }

    if (child_offset_segment >= 0) {
      const int c = add_joint(unique_name(spec.name + "_child_offset", false), child_offset_segment,
                              child.segment);
      osim::set_inverse_constant_joint(model().joints[c], child.translation, child.orientation);
    }
  }

  Dof dof_of(const osim::Function& f, int coordinate, double scale) {
    Dof dof;
    if (f.is_constant()) {
      dof.terms.push_back(DofTerm::make_constant(f.constant * scale));
      return dof;
    }
    ScalarFunction curve = *f.curve;
    if (scale != 1.0) curve.scale(1.0, scale);
    dof.terms.push_back(DofTerm::make_function(add_function(curve), coordinate));
    return dof;
  }

  void warn_unknown_joint_children(const JointSpec& spec) {
    for (pugi::xml_node p : spec.node.children()) {
      if (!is_element(p)) continue;
      if (in_list(p.name(),
                  {"socket_parent_frame", "socket_child_frame", "coordinates", "CoordinateSet",
                   "frames", "SpatialTransform", "parent_body", "location_in_parent",
                   "orientation_in_parent", "location", "orientation", "reverse"})) {
        continue;
      }
      warn_unknown(p, "joint " + spec.name);
    }
  }

  void check_connected() {
    Model& m = model();
    for (std::size_t s = 1; s < m.segments.size(); ++s) {
      if (child_joint_count_[s] == 0) {
        doc_.fail(segment_nodes_[s],
                  "body " + m.segments[s].name + " is not connected to the model by any joint");
      }
      if (child_joint_count_[s] > 1) {
        doc_.fail(segment_nodes_[s], "body " + m.segments[s].name +
                                         " is the child of more than one joint (a closed loop)");
      }
    }
    try {
      State state(m);  // plans the walk from ground: finds loops and islands
    } catch (const std::invalid_argument& e) {
      doc_.fail(model_node_, std::string("the joints do not form a tree from ground: ") + e.what());
    }
  }

  // --- markers --------------------------------------------------------------------

  int frame_segment(const pugi::xml_node& holder, const std::string& what) {
    pugi::xml_node socket = holder.child("socket_parent_frame");
    if (!socket) socket = holder.child("body");
    if (!socket) doc_.fail(holder, what + " names no body (<socket_parent_frame> or <body>)");
    const std::string path = Document::text(socket);
    const int s = segment_of_body(Document::last_component(path));
    if (s < 0) doc_.fail(socket, what + ": '" + path + "' is not a body of the model");
    return s;
  }

  void read_markers() {
    for (const pugi::xml_node& n : objects_of(model_node_.child("MarkerSet"))) {
      if (!named(n, "Marker")) {
        warn_unknown(n, "MarkerSet");
        continue;
      }
      Marker marker;
      marker.name = n.attribute("name").as_string();
      const int s = frame_segment(n, "marker " + marker.name);
      marker.position = vector3(n, "location", false);
      marker.fixed = doc_.child_flag(n, "fixed", false);
      model().segments[s].markers.push_back(marker);
    }
  }

  // --- forces ---------------------------------------------------------------------

  void read_forces() {
    const pugi::xml_node set = model_node_.child("ForceSet");
    for (const pugi::xml_node& f : objects_of(set)) {
      if (is_muscle_type(f.name())) {
        read_muscle(f);
      } else {
        doc_.warn(f, std::string("force ") + f.attribute("name").as_string() + " of type <" +
                         f.name() + "> is not imported (only muscles are)");
      }
    }
    // Groups: ObjectGroup members name muscles.
    for (pugi::xml_node g : set.child("groups").children("ObjectGroup")) {
      const std::string group = g.attribute("name").as_string();
      for (const std::string& member : Document::words(g.child("members"))) {
        const int muscle = model().find_muscle(member);
        if (muscle < 0) {
          doc_.warn(g, "group " + group + ": member " + member + " is not an imported muscle");
          continue;
        }
        model().muscles[muscle].groups.push_back(group);
      }
    }
  }

  void set_parameter(Muscle& muscle, MuscleParameter p, const pugi::xml_node& n,
                     const char* element) {
    const pugi::xml_node e = n.child(element);
    if (!e) return;
    const double v = doc_.child_number(n, element, 0.0);
    bool ok = true;
    switch (p) {
      case MuscleParameter::MaxForce:
        ok = v >= 0.0;
        break;
      case MuscleParameter::PennationAngle:
        ok = v >= 0.0 && v < M_PI / 2;
        break;
      default:
        ok = v > 0.0;
        break;
    }
    if (!ok) {
      doc_.fail(e, "muscle " + muscle.name + ": <" + element + "> " + Document::text(e) +
                       " is out of range");
    }
    muscle.parameter(p) = v;
  }

  // The model of a muscle of class `type` (Millard2012EquilibriumMuscle,
  // Thelen2003Muscle) from its properties; parameters it refuses are an error at
  // the muscle, properties it does not have a warning.
  std::shared_ptr<const MuscleModel> muscle_model(const pugi::xml_node& n, const std::string& name,
                                                  const std::string& type,
                                                  const MuscleModelProperties& properties) {
    std::vector<std::string> ignored;
    std::shared_ptr<const MuscleModel> model;
    try {
      model = make_muscle_model(type, properties, &ignored);
    } catch (const std::invalid_argument& e) {
      doc_.fail(n, "muscle " + name + ": " + e.what());
    }
    for (const std::string& property : ignored) {
      doc_.warn(n, "muscle " + name + ": " + type + " has no property " + property +
                       "; it is not used");
    }
    return model;
  }

  void read_muscle(const pugi::xml_node& n) {
    Muscle muscle;
    muscle.name = n.attribute("name").as_string();
    if (muscle.name.empty()) doc_.fail(n, std::string("a ") + n.name() + " without a name");
    if (model().find_muscle(muscle.name) >= 0) {
      doc_.fail(n, "a second muscle named '" + muscle.name + "'");
    }
    const std::string type = n.name();
    const int index = static_cast<int>(model().muscles.size());

    const pugi::xml_node path = n.child("GeometryPath");
    if (!path) doc_.fail(n, "muscle " + muscle.name + " has no <GeometryPath>");
    read_path(path, muscle, index);

    set_parameter(muscle, MuscleParameter::MaxForce, n, "max_isometric_force");
    set_parameter(muscle, MuscleParameter::OptimalFiberLength, n, "optimal_fiber_length");
    set_parameter(muscle, MuscleParameter::TendonSlackLength, n, "tendon_slack_length");
    set_parameter(muscle, MuscleParameter::PennationAngle, n, "pennation_angle_at_optimal");
    set_parameter(muscle, MuscleParameter::PennationAngle, n, "pennation_angle");
    set_parameter(muscle, MuscleParameter::MaxContractionVelocity, n, "max_contraction_velocity");

    std::set<std::string> known = {"appliesForce",
                                   "isDisabled",
                                   "min_control",
                                   "max_control",
                                   "optimal_force",
                                   "GeometryPath",
                                   "max_isometric_force",
                                   "optimal_fiber_length",
                                   "tendon_slack_length",
                                   "pennation_angle_at_optimal",
                                   "pennation_angle",
                                   "max_contraction_velocity",
                                   "activation_time_constant",
                                   "deactivation_time_constant",
                                   "ignore_tendon_compliance",
                                   "ignore_activation_dynamics",
                                   "default_activation",
                                   "default_fiber_length",
                                   "minimum_activation",
                                   "maximum_pennation_angle",
                                   "fv_linear_extrap_threshold",
                                   "maximum_pennation_angle",
                                   "time_scale",
                                   "activation1",
                                   "activation2",
                                   "damping",
                                   "mass",
                                   "activation_function"};
    if (type == "Thelen2003Muscle") {
      osim::ThelenParameters p;
      p.fmax_tendon_strain = doc_.child_number(n, "FmaxTendonStrain", p.fmax_tendon_strain);
      p.fmax_muscle_strain = doc_.child_number(n, "FmaxMuscleStrain", p.fmax_muscle_strain);
      p.kshape_active = doc_.child_number(n, "KshapeActive", p.kshape_active);
      p.kshape_passive = doc_.child_number(n, "KshapePassive", p.kshape_passive);
      p.af = doc_.child_number(n, "Af", p.af);
      p.flen = doc_.child_number(n, "Flen", p.flen);
      p.fv_linear_extrap_threshold =
          doc_.child_number(n, "fv_linear_extrap_threshold", p.fv_linear_extrap_threshold);
      if (!(p.fmax_tendon_strain > 0) || !(p.fmax_muscle_strain > 0) || !(p.kshape_active > 0) ||
          !(p.kshape_passive > 0) || !(p.af > 0) || !(p.flen > 1)) {
        doc_.fail(n, "muscle " + muscle.name +
                         ": Thelen curve parameters out of range "
                         "(strains, shapes and Af must be > 0, Flen > 1)");
      }
      MuscleModelProperties properties;
      for (const char* name : {"FmaxTendonStrain", "FmaxMuscleStrain", "KshapeActive",
                               "KshapePassive", "Af", "Flen", "fv_linear_extrap_threshold",
                               "maximum_pennation_angle", "minimum_activation"}) {
        if (n.child(name)) properties.emplace_back(name, doc_.child_number(n, name, 0.0));
      }
      muscle.model = muscle_model(n, muscle.name, type, properties);
      muscle.curve(MuscleCurve::ActiveForceLength) = osim::thelen_active_curve(p);
      muscle.curve(MuscleCurve::PassiveForceLength) = osim::thelen_passive_curve(p);
      muscle.curve(MuscleCurve::TendonForceLength) = osim::thelen_tendon_curve(p);
      muscle.curve(MuscleCurve::ForceVelocity) = osim::thelen_force_velocity_curve(p);
      known.insert(
          {"FmaxTendonStrain", "FmaxMuscleStrain", "KshapeActive", "KshapePassive", "Af", "Flen"});
    } else if (type == "Millard2012EquilibriumMuscle") {
      // Its own properties, and those of its four curve objects as "Curve.property";
      // an empty optional property stays unset (the curve derives it).
      MuscleModelProperties properties;
      for (const char* name : {"fiber_damping", "maximum_pennation_angle", "minimum_activation"}) {
        if (n.child(name)) properties.emplace_back(name, doc_.child_number(n, name, 0.0));
      }
      if (n.child("ignore_tendon_compliance")) {
        properties.emplace_back("ignore_tendon_compliance",
                                doc_.child_flag(n, "ignore_tendon_compliance", false) ? 1.0 : 0.0);
      }
      for (const char* curve : {"ActiveForceLengthCurve", "ForceVelocityCurve",
                                "FiberForceLengthCurve", "TendonForceLengthCurve"}) {
        for (pugi::xml_node c : n.child(curve).children()) {
          if (!is_element(c) || Document::text(c).empty()) continue;
          properties.emplace_back(std::string(curve) + "." + c.name(),
                                  doc_.child_number(n.child(curve), c.name(), 0.0));
        }
      }
      muscle.model = muscle_model(n, muscle.name, type, properties);
      for (int c = 0; c < kMuscleCurveCount; ++c) {
        muscle.curves[c] = muscle.model->sampled_curve(static_cast<MuscleCurve>(c));
      }
      known.insert({"ActiveForceLengthCurve", "ForceVelocityCurve", "FiberForceLengthCurve",
                    "TendonForceLengthCurve", "fiber_damping", "MuscleFixedWidthPennationModel",
                    "MuscleFirstOrderActivationDynamicModel"});
    } else {
      // Schutte 1993 and Delp 1990: the curves are functions in the file. OpenSim's
      // Schutte1993Muscle_Deprecated finds its equilibrium its own way: its model.
      if (is_muscle_model_kind(type)) {
        MuscleModelProperties properties;
        for (const char* name : {"time_scale", "activation1", "activation2", "damping"}) {
          if (n.child(name)) properties.emplace_back(name, doc_.child_number(n, name, 0.0));
        }
        muscle.model = muscle_model(n, muscle.name, type, properties);
      }
      const std::pair<const char*, MuscleCurve> curves[] = {
          {"tendon_force_length_curve", MuscleCurve::TendonForceLength},
          {"active_force_length_curve", MuscleCurve::ActiveForceLength},
          {"passive_force_length_curve", MuscleCurve::PassiveForceLength},
          {"force_velocity_curve", MuscleCurve::ForceVelocity}};
      for (const auto& [element, curve] : curves) {
        known.insert(element);
        const pugi::xml_node holder = n.child(element);
        // Older files name the function itself for the curve (<SimmSpline
        // name="tendon_force_length_curve">), as the wrist model does.
        pugi::xml_node named_function;
        for (pugi::xml_node c : n.children()) {
          if (osim::is_function_element(c) && std::string(c.attribute("name").as_string()) == element) {
            named_function = c;
          }
        }
        if (!holder && !named_function) continue;
        const pugi::xml_node fn = holder ? osim::function_child(holder) : named_function;
        if (!fn)
          doc_.fail(holder, "muscle " + muscle.name + ": <" + element + "> holds no function");
        osim::Function f =
            osim::read_function(doc_, fn, 0.0, 0.0, "muscle " + muscle.name + ", " + element);
        muscle.curve(curve) =
            f.curve ? *f.curve
                    : ScalarFunction(FunctionKind::Linear, {0.0, 1.0}, {f.constant, f.constant});
      }
    }
    for (pugi::xml_node p : n.children()) {
      const bool named_curve =
          osim::is_function_element(p) && known.count(p.attribute("name").as_string());
      if (is_element(p) && !known.count(p.name()) && !named_curve) {
        warn_unknown(p, "muscle " + muscle.name);
      }
    }
    model().muscles.push_back(std::move(muscle));
  }

  void read_path(const pugi::xml_node& path, Muscle& muscle, int index) {
    pugi::xml_node points = path.child("PathPointSet");
    for (const pugi::xml_node& p : objects_of(points)) {
      const std::string what =
          "muscle " + muscle.name + ", path point " + p.attribute("name").as_string();
      PathPoint point;
      point.segment = frame_segment(p, what);
      point.position = vector3(p, "location", false);
      if (named(p, "ConditionalPathPoint")) {
        pugi::xml_node c = p.child("socket_coordinate");
        if (!c) c = p.child("coordinate");
        if (!c) doc_.fail(p, what + " names no coordinate");
        CoordinateRange range;
        range.coordinate = coordinate_named(c, Document::last_component(Document::text(c)), what);
        const std::vector<double> r = doc_.child_numbers(p, "range", 2);
        if (r[0] > r[1])
          doc_.fail(p.child("range"), what + ": the range's minimum is above its maximum");
        range.min = r[0];
        range.max = r[1];
        point.ranges.push_back(range);
      } else if (named(p, "MovingPathPoint")) {
        static const char* const locations[] = {"x_location", "y_location", "z_location"};
        static const char* const sockets[] = {"socket_x_coordinate", "socket_y_coordinate",
                                              "socket_z_coordinate"};
        static const char* const coordinates[] = {"x_coordinate", "y_coordinate", "z_coordinate"};
        for (int axis = 0; axis < 3; ++axis) {
          const pugi::xml_node holder = p.child(locations[axis]);
          if (!holder) continue;
          const pugi::xml_node fn = osim::function_child(holder);
          if (!fn) doc_.fail(holder, what + ": <" + locations[axis] + "> holds no function");
          pugi::xml_node c = p.child(sockets[axis]);
          if (!c) c = p.child(coordinates[axis]);
          int coordinate = -1;
          if (c && !Document::text(c).empty()) {
            coordinate = coordinate_named(c, Document::last_component(Document::text(c)), what);
          }
          const Coordinate* co = coordinate >= 0 ? &model().coordinates[coordinate] : nullptr;
          osim::Function f =
              osim::read_function(doc_, fn, co ? co->range_min : 0.0, co ? co->range_max : 0.0,
                                  what + ", " + locations[axis]);
          if (f.is_constant()) {
            point.position[axis] = f.constant;
            continue;
          }
          if (!co)
            doc_.fail(holder, what + ": <" + locations[axis] + "> varies but names no coordinate");
          point.moving[axis] = PointMotion{add_function(*f.curve), coordinate};
          point.position[axis] = f.curve->value(co->default_value);
        }
      } else if (!named(p, "PathPoint")) {
        doc_.fail(p, what + ": path point type <" + p.name() + "> is not supported");
      }
      for (pugi::xml_node c : p.children()) {
        if (!is_element(c)) continue;
        if (in_list(c.name(), {"location", "body", "socket_parent_frame", "socket_coordinate",
                               "coordinate", "range", "x_location", "y_location", "z_location",
                               "socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate",
                               "x_coordinate", "y_coordinate", "z_coordinate", "displayer"})) {
          continue;
        }
        warn_unknown(c, what);
      }
      muscle.points.push_back(point);
    }
    if (muscle.points.size() < 2) {
      doc_.fail(path, "muscle " + muscle.name + " has fewer than two path points");
    }
    read_path_wraps(path.child("PathWrapSet"), muscle.name, index);
    for (pugi::xml_node c : path.children()) {
      if (!is_element(c)) continue;
      if (in_list(c.name(), {"PathPointSet", "PathWrapSet", "VisibleObject", "Appearance",
                             "default_color"})) {
        continue;
      }
      warn_unknown(c, "the path of muscle " + muscle.name);
    }
  }

  // --- what is read but not used --------------------------------------------------

  void read_other_sets() {
    for (const pugi::xml_node& c : objects_of(model_node_.child("ConstraintSet"))) {
      std::string detail;
      if (named(c, "CoordinateCouplerConstraint") && apply_linear_coupler(c)) continue;
      if (named(c, "CoordinateCouplerConstraint")) {
        detail = " (" + Document::child_text(c, "dependent_coordinate_name") + " follows " +
                 Document::child_text(c, "independent_coordinate_names") +
                 " in OpenSim; here it moves on its own)";
      }
      doc_.warn(c, std::string("constraint ") + c.attribute("name").as_string() + " of type <" +
                       c.name() + "> is not enforced" + detail);
    }
    for (const char* set : {"ContactGeometrySet", "ControllerSet", "ComponentSet", "ProbeSet"}) {
      for (const pugi::xml_node& c : objects_of(model_node_.child(set))) {
        doc_.warn(c, std::string("<") + c.name() + "> " + c.attribute("name").as_string() + " in " +
                         set + " is not imported");
      }
    }
  }

  // A CoordinateCouplerConstraint whose function is linear, q_d = k (s q_i + b), holds
  // exactly when every use of q_d (joint functions, conditional ranges, moving points)
  // becomes a use of q_i: a function g(q_d) is g(k s q_i + k b), the same kind of
  // function on the knots mapped back through the line (cubic splines and lines are
  // unchanged by an affine change of variable). False when it is not of that form.
  bool apply_linear_coupler(const pugi::xml_node& c) {
    const pugi::xml_node fn = osim::function_child(c.child("coupled_coordinates_function"));
    const std::vector<std::string> independent =
        Document::words(c.child("independent_coordinate_names"));
    const std::string dependent_name = Document::child_text(c, "dependent_coordinate_name");
    if (!fn || !named(fn, "LinearFunction") || independent.size() != 1) return false;
    if (!doc_.child_flag(c, "isEnforced", true) || doc_.child_flag(c, "isDisabled", false)) {
      doc_.warn(c, std::string("constraint ") + c.attribute("name").as_string() +
                       " is not enforced in the file; ignored");
      return true;
    }
    const int d = coordinate_named(c, dependent_name, "constraint");
    const int i = coordinate_named(c, independent[0], "constraint");
    const std::vector<double> coefficients = doc_.child_numbers(fn, "coefficients", 2);
    const double k = doc_.child_number(c, "scale_factor", 1.0);
    const double slope = k * coefficients[0], intercept = k * coefficients[1];
    if (slope == 0.0 || d == i) return false;
    Model& m = model();
    std::set<int> rewritten;
    auto rewrite_function = [&](int f) {
      if (!rewritten.insert(f).second) return;
      const ScalarFunction& old = m.functions[f].curve;
      std::vector<double> x = old.x(), y = old.y();
      for (double& v : x) v = (v - intercept) / slope;
      if (slope < 0) {
        std::reverse(x.begin(), x.end());
        std::reverse(y.begin(), y.end());
      }
      m.functions[f].curve = ScalarFunction(old.kind(), x, y);
    };
    for (Joint& joint : m.joints) {
      for (Dof& dof : joint.dofs) {
        for (DofTerm& term : dof.terms) {
          if (term.kind != DofTerm::Kind::Function || term.coordinate != d) continue;
          rewrite_function(term.function);
          term.coordinate = i;
        }
      }
    }
    for (Muscle& muscle : m.muscles) {
      for (PathPoint& point : muscle.points) {
        for (CoordinateRange& range : point.ranges) {
          if (range.coordinate != d) continue;
          double lo = (range.min - intercept) / slope, hi = (range.max - intercept) / slope;
          if (lo > hi) std::swap(lo, hi);
          range = CoordinateRange{i, lo, hi};
        }
        for (auto& motion : point.moving) {
          if (!motion || motion->coordinate != d) continue;
          rewrite_function(motion->function);
          motion->coordinate = i;
        }
      }
    }
    doc_.warn(c, "constraint " + std::string(c.attribute("name").as_string()) + ": " +
                     dependent_name + " follows " + independent[0] +
                     " exactly (its uses are now functions of " + independent[0] + "); " +
                     dependent_name + " itself no longer moves anything");
    return true;
  }

  Document doc_;
  std::string path_;
  OsimImport out_;
  pugi::xml_node model_node_;
  std::string ground_name_ = "ground";
  std::set<std::string> body_names_;
  std::set<std::string> joint_names_;
  std::vector<pugi::xml_node> segment_nodes_;
  std::vector<std::pair<pugi::xml_node, std::string>> mesh_nodes_;
  struct PendingPathWrap {
    pugi::xml_node node;
    int muscle = -1;
    std::string object;
    MuscleWrap wrap;
  };
  std::vector<PendingPathWrap> pending_path_wraps_;
  std::vector<JointSpec> joints_;
  std::set<int> explicit_motion_;
  std::vector<int> child_joint_count_;
};

}  // namespace

OsimImport import_osim(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw ParseError({path, 0, 0}, "no such file");
  return Reader(path).read();
}

LoadedModel read_osim(const std::string& path) {
  return import_osim(path).loaded;
}

}  // namespace reconsim
