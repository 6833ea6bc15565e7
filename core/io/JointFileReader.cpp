#include "reconsim/io/JointFileReader.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "reconsim/io/NumberFormat.h"
#include "reconsim/io/TokenStream.h"
#include "reconsim/model/Units.h"

namespace reconsim {

std::optional<Dialect> detect_dialect(const std::vector<Token>& tokens) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i].text;
    if (t == "beginjoint" || t == "beginJoint") {
      if (i + 1 < tokens.size() && tokens[i + 1].text == "(") return Dialect::Simm1990;
      return Dialect::Simm;
    }
    if (t == "begincoordinate" || t == "begincoord" || t == "force_max" || t == "ranges") {
      return Dialect::Simm1990;
    }
    if (t == "begingencoord" || t == "segments" || t == "max_force") return Dialect::Simm;
  }
  return std::nullopt;
}

namespace {

// A name used before (or without) its definition, checked at the end of the file.
struct NameReference {
  std::string name;
  SourceLocation where;
};

struct PendingTerm {
  int joint;
  int dof;
  std::size_t term;
  NameReference function;
  NameReference coordinate;
};

// A wrap object's segment, resolved once every segment is read.
struct PendingWrap {
  NameReference segment;
};

// The body-fixed x-y-z angles (radians) of a rotation matrix R = Rx(a) Ry(b) Rz(c),
// with b in [-pi/2, pi/2]; at b = +-pi/2 (where only a +- c is defined) c is 0.
Eigen::Vector3d body_xyz_angles(const Eigen::Matrix3d& r) {
  const double sb = std::clamp(r(0, 2), -1.0, 1.0);
  const double b = std::asin(sb);
  if (std::abs(sb) < 1.0 - 1e-12) {
    return {std::atan2(-r(1, 2), r(2, 2)), b, std::atan2(-r(0, 1), r(0, 0))};
  }
  return {std::atan2(r(2, 1), r(1, 1)), b, 0.0};
}

struct PendingJoint {
  NameReference parent;
  NameReference child;
  SourceLocation where;
};

// Values whose units are known only once every joint is read (a coordinate is
// rotational unless only translations use it).
struct RawCoordinate {
  bool has_range = false;
  double range_min = 0.0;
  double range_max = 0.0;
  bool has_default = false;
  double default_value = 0.0;
  SourceLocation where;
};

bool is_joint_block_end(const std::string& t) {
  return t == "endjoint" || t == "endJoint";
}

class JointFileParser {
 public:
  JointFileParser(std::vector<Token> tokens, const std::string& file_name,
                  const ReadOptions& options)
      : dialect_(options.dialect ? *options.dialect
                                 : detect_dialect(tokens).value_or(Dialect::Simm)),
        ts_(std::move(tokens), file_name) {
    result_.dialect = dialect_;
  }

  JointFileResult parse() {
    while (!ts_.at_end()) parse_top_level();
    resolve_joints();
    resolve_wraps();
    resolve_terms();
    assign_coordinate_kinds();
    convert_units();
    return std::move(result_);
  }

 private:
  Model& model() { return result_.model; }

  void parse_top_level() {
    const Token& keyword = ts_.next("a keyword");
    const std::string& k = keyword.text;
    if (k == "name") {
      model().name = required_rest_of_line(keyword, "a model name");
    } else if (k == "length_units") {
      model().length_units = ts_.next("length units").text;
    } else if (k == "force_units") {
      model().force_units = ts_.next("force units").text;
    } else if (k == "bone_path") {
      model().bone_path = ts_.next("a folder").text;
    } else if (k == "muscle_file") {
      const Token& file = ts_.next("a muscle file name");
      result_.muscle_file = file.text;
      result_.muscle_file_where = file.where;
    } else if (k == "beginsegment") {
      parse_segment(keyword);
    } else if (k == "begingencoord" || k == "begincoordinate" || k == "begincoord") {
      parse_coordinate(keyword);
    } else if (k == "beginjoint" || k == "beginJoint") {
      parse_joint(keyword);
    } else if (k == "beginfunction" || k == "beginnaturalcubicspline") {
      parse_function(keyword, FunctionKind::NaturalCubicSpline);
    } else if (k == "beginlinearfunction") {
      parse_function(keyword, FunctionKind::Linear);
    } else if (k == "beginstepfunction") {
      parse_function(keyword, FunctionKind::Step);
    } else if (k == "beginwrapobject") {
      parse_wrap_object(keyword);
    } else if (k == "begingcvspline") {
      ts_.fail(keyword.where,
               "GCV splines (begingcvspline) are not supported; "
               "use beginnaturalcubicspline");
    } else if (k.rfind("begin", 0) == 0) {
      ts_.fail(keyword.where, "unsupported block '" + k + "' in a joint file");
    } else if (k.rfind("end", 0) == 0) {
      ts_.fail(keyword.where, "'" + k + "' without a matching begin");
    } else {
      ts_.fail(keyword.where, "unknown keyword '" + k + "' in a joint file");
    }
  }

  std::string required_rest_of_line(const Token& keyword, const char* what) {
    std::string text = ts_.rest_of_line(keyword);
    if (text.empty()) ts_.fail(keyword.where, std::string("'") + keyword.text + "' needs " + what);
    return text;
  }

  // A block name: a plain word on the keyword's line, not a keyword of the file.
  Token block_name(const Token& keyword, const char* what) {
    if (!ts_.same_line(keyword)) {
      ts_.fail(keyword.where, std::string("'") + keyword.text + "' needs " + what);
    }
    const Token& name = ts_.next(what);
    if (name.text == "(" || name.text == ")" || name.text == "," ||
        name.text.rfind("end", 0) == 0 || name.text.rfind("begin", 0) == 0) {
      ts_.fail(name.where,
               std::string("'") + keyword.text + "' needs " + what + ", found '" + name.text + "'");
    }
    return name;
  }

  void check_unique(std::map<std::string, SourceLocation>& defined, const Token& name,
                    const char* kind) {
    auto [it, inserted] = defined.emplace(name.text, name.where);
    if (!inserted) {
      ts_.fail(name.where, std::string("duplicate ") + kind + " '" + name.text +
                               "' (first defined at " + it->second.to_string() + ")");
    }
  }

  // ---- segments -------------------------------------------------------------

  void parse_segment(const Token& keyword) {
    const Token name = block_name(keyword, "a segment name");
    check_unique(segment_names_, name, "segment");
    Segment segment;
    segment.name = name.text;
    bool has_scale = false;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    for (;;) {
      const Token& t = ts_.next("'endsegment'");
      if (t.text == "endsegment") break;
      if (t.text == "bone") {
        segment.bone_files.push_back(ts_.next("a bone file name").text);
      } else if (t.text == "beginfiles") {
        while (!ts_.accept("endfiles")) {
          const Token& file = ts_.next("'endfiles'");
          if (file.text == "endsegment" || file.text.rfind("begin", 0) == 0) {
            ts_.fail(file.where, "'" + file.text + "' inside the bone files of segment " +
                                     segment.name + ": 'endfiles' is missing");
          }
          segment.bone_files.push_back(file.text);
        }
      } else if (t.text == "files:" || t.text == "files") {
        declared_file_count_ = ts_.next_count("the number of bone files", 1000);
      } else if (t.text == "filenames:" || t.text == "filenames") {
        // 1990: `files: N` then `filenames: a b ...` with N names.
        for (int i = 0; i < declared_file_count_; ++i) {
          const Token& file = ts_.next("a bone file name");
          if (file.text == "endsegment" || file.text.rfind("begin", 0) == 0) {
            ts_.fail(t.where, "'files: " + std::to_string(declared_file_count_) + "' declares " +
                                  std::to_string(declared_file_count_) + " bone files but '" +
                                  t.text + "' lists " + std::to_string(i));
          }
          segment.bone_files.push_back(file.text);
        }
        declared_file_count_ = 0;
      } else if (t.text == "marker") {
        segment.markers.push_back(parse_marker(t, segment.name));
      } else if (t.text == "scale") {
        // SIMM's scale of every bone of the segment (not of its joints or points).
        if (has_scale) ts_.fail(t.where, "'scale' given twice in segment " + segment.name);
        has_scale = true;
        for (int i = 0; i < 3; ++i) {
          const Token& value = ts_.peek("a scale factor");
          scale[i] = ts_.next_number("a scale factor");
          if (scale[i] == 0.0) {
            ts_.fail(value.where,
                     "segment " + segment.name + ": a scale factor of 0 would flatten its bones");
          }
        }
      } else if (t.text == "name:" || t.text == "name") {
        // The 1990 dialect's display name ("right_shank"); the segment is known by
        // the word after beginsegment, which the muscle file refers to.
        required_rest_of_line(t, "a name");
      } else if (t.text.rfind("begin", 0) == 0 || is_joint_block_end(t.text) ||
                 t.text == "endgencoord" || t.text == "endfunction") {
        ts_.fail(t.where,
                 "'" + t.text + "' inside segment " + segment.name + ": 'endsegment' is missing");
      } else {
        ts_.fail(t.where, "unknown keyword '" + t.text + "' in segment " + segment.name);
      }
    }
    if (has_scale && scale != Eigen::Vector3d::Ones()) {
      segment.bone_scales.assign(segment.bone_files.size(), scale);
    }
    model().segments.push_back(std::move(segment));
  }

  // `marker NAME x y z [weight] [fixed|hidden|visible]...`, all on the keyword's line. The
  // position is in the segment's frame, in the file's length units like the joints'
  // translations (which the reader takes as metres).
  Marker parse_marker(const Token& keyword, const std::string& segment) {
    const Token name = block_name(keyword, "a marker name");
    // Procedures find a marker by its name alone, so it names one point in the model.
    check_unique(marker_names_, name, "marker");
    Marker marker;
    marker.name = name.text;
    for (int i = 0; i < 3; ++i) {
      if (!ts_.same_line(keyword)) {
        ts_.fail(keyword.where, "marker " + marker.name + " in segment " + segment +
                                    " needs 3 numbers x y z; found " + std::to_string(i));
      }
      marker.position[i] = ts_.next_number("a marker coordinate");
    }
    bool has_weight = false, has_flag = false, visible = false;
    while (ts_.same_line(keyword)) {
      const Token& t = ts_.peek("");
      double value;
      if (!has_weight && !has_flag && TokenStream::parse_number(t.text, value)) {
        marker.weight = ts_.next_number("the marker's weight");
        if (marker.weight < 0.0) {
          ts_.fail(t.where,
                   "marker " + marker.name + ": the weight must not be negative, found " + t.text);
        }
        has_weight = true;
        continue;
      }
      ts_.next("");
      if (t.text == "fixed") {
        marker.fixed = true;
      } else if (t.text == "hidden") {
        marker.hidden = true;
      } else if (t.text == "visible") {
        visible = true;
      } else {
        ts_.fail(t.where, "marker " + marker.name + ": expected fixed, hidden or visible" +
                              (has_weight || has_flag ? "" : " (or a weight)") + ", found '" +
                              t.text + "'");
      }
      if (marker.hidden && visible) {
        ts_.fail(t.where, "marker " + marker.name + " is both hidden and visible");
      }
      has_flag = true;
    }
    return marker;
  }

  // ---- generalized coordinates ----------------------------------------------

  static bool is_coordinate_end(const std::string& t) {
    return t == "endgencoord" || t == "endcoordinate" || t == "endcoord";
  }

  bool parse_yes_no(const char* what) {
    const Token& t = ts_.next(what);
    if (t.text == "yes" || t.text == "true" || t.text == "1") return true;
    if (t.text == "no" || t.text == "false" || t.text == "0") return false;
    ts_.fail(t.where, std::string("expected yes or no for ") + what + ", found '" + t.text + "'");
  }

  void parse_coordinate(const Token& keyword) {
    const Token name = block_name(keyword, "a coordinate name");
    check_unique(coordinate_names_, name, "coordinate");
    Coordinate coordinate;
    coordinate.name = name.text;
    RawCoordinate raw;
    raw.where = name.where;
    for (;;) {
      const Token& t = ts_.next("the end of the coordinate block");
      if (is_coordinate_end(t.text)) break;
      if (t.text == "range") {
        double a = ts_.next_number("the range's first value");
        double b = ts_.next_number("the range's second value");
        if (a > b) std::swap(a, b);  // Chapter 3 writes `range 0.0 -90.0`
        // Several ranges (Chapter 3's knee) together make the range of motion.
        raw.range_min = raw.has_range ? std::min(raw.range_min, a) : a;
        raw.range_max = raw.has_range ? std::max(raw.range_max, b) : b;
        raw.has_range = true;
        // The 1990 dialect labels each range for the plot menus.
        if (ts_.same_line(t) && !is_keyword_like(ts_.peek("").text)) {
          const std::string label = ts_.next("a range label").text;
          if (coordinate.range_label.empty()) coordinate.range_label = label;
        }
      } else if (t.text == "default_value") {
        raw.default_value = ts_.next_number("the default value");
        raw.has_default = true;
      } else if (t.text == "clamped") {
        coordinate.clamped = parse_yes_no("clamped");
      } else if (t.text == "locked") {
        coordinate.locked = parse_yes_no("locked");
      } else if (t.text == "keys") {
        coordinate.keys.push_back(ts_.next("a key").text);
        while (ts_.same_line(t)) coordinate.keys.push_back(ts_.next("a key").text);
      } else if (t.text.rfind("begin", 0) == 0 || t.text.rfind("end", 0) == 0) {
        ts_.fail(t.where, "'" + t.text + "' inside coordinate " + coordinate.name +
                              ": the end of the coordinate block is missing");
      } else {
        ts_.fail(t.where, "unknown keyword '" + t.text + "' in coordinate " + coordinate.name);
      }
    }
    if (!raw.has_range) ts_.fail(name.where, "coordinate " + coordinate.name + " has no range");
    raw_coordinates_.push_back(raw);
    model().coordinates.push_back(std::move(coordinate));
  }

  static bool is_keyword_like(const std::string& t) {
    static const std::set<std::string> keywords = {"range",         "default_value", "clamped",
                                                   "locked",        "keys",          "endgencoord",
                                                   "endcoordinate", "endcoord"};
    return keywords.count(t) > 0;
  }

  // ---- joints -----------------------------------------------------------------

  void parse_joint(const Token& keyword) {
    Joint joint;
    PendingJoint pending;
    pending.where = keyword.where;
    Token name_token = keyword;
    bool has_name = false;
    bool has_segments = false;
    if (ts_.next_is("(")) {
      // 1990: beginjoint (PARENT,CHILD), the name follows in a `name` line.
      ts_.expect("(");
      const Token& parent = ts_.next("the parent segment");
      ts_.expect(",");
      const Token& child = ts_.next("the child segment");
      ts_.expect(")");
      pending.parent = {parent.text, parent.where};
      pending.child = {child.text, child.where};
      has_segments = true;
    } else {
      name_token = block_name(keyword, "a joint name");
      joint.name = name_token.text;
      has_name = true;
    }
    std::array<bool, kDofCount> dof_seen{};
    std::array<bool, 3> axis_seen{};
    bool order_seen = false;
    for (;;) {
      const Token& t = ts_.next("'endjoint'");
      if (is_joint_block_end(t.text)) break;
      if (t.text == "name") {
        name_token = ts_.next("a joint name");
        joint.name = name_token.text;
        has_name = true;
      } else if (t.text == "segments") {
        if (!ts_.same_line(t)) {
          ts_.fail(t.where, "'segments' needs the parent and the child segment");
        }
        const Token& parent = ts_.next("the parent segment");
        if (!ts_.same_line(t)) {
          ts_.fail(t.where,
                   "'segments' needs the parent and the child segment; found only " + parent.text);
        }
        const Token& child = ts_.next("the child segment");
        pending.parent = {parent.text, parent.where};
        pending.child = {child.text, child.where};
        has_segments = true;
      } else if (t.text == "order") {
        if (order_seen) ts_.fail(t.where, "'order' given twice in joint " + joint.name);
        order_seen = true;
        parse_order(t, joint);
      } else if (t.text == "axis1" || t.text == "axis2" || t.text == "axis3") {
        const int axis = t.text[4] - '1';
        if (axis_seen[axis]) ts_.fail(t.where, t.text + " given twice in joint " + joint.name);
        axis_seen[axis] = true;
        parse_axis(t, joint.axes[axis]);
      } else if (int dof = dof_index(t.text); dof >= 0) {
        if (dof_seen[dof]) ts_.fail(t.where, t.text + " given twice in joint " + joint.name);
        dof_seen[dof] = true;
        parse_dof(t, dof, joint);
      } else if (t.text.rfind("begin", 0) == 0 || t.text.rfind("end", 0) == 0) {
        ts_.fail(t.where,
                 "'" + t.text + "' inside joint " + joint.name + ": 'endjoint' is missing");
      } else {
        ts_.fail(t.where, "unknown keyword '" + t.text + "' in joint " + joint.name);
      }
    }
    // A degree of freedom the file leaves out is the constant 0.
    for (int dof = 0; dof < kDofCount; ++dof) {
      if (joint.dofs[dof].terms.empty()) joint.dofs[dof].terms.push_back(DofTerm::make_constant(0));
    }
    if (!has_name) ts_.fail(keyword.where, "joint has no name");
    if (!has_segments) ts_.fail(keyword.where, "joint " + joint.name + " names no segments");
    check_unique(joint_names_, name_token, "joint");
    model().joints.push_back(std::move(joint));
    pending_joints_.push_back(std::move(pending));
  }

  static int dof_index(const std::string& t) {
    static const char* const names[kDofCount] = {"tx", "ty", "tz", "r1", "r2", "r3"};
    for (int i = 0; i < kDofCount; ++i) {
      if (t == names[i]) return i;
    }
    return -1;
  }

  void parse_order(const Token& keyword, Joint& joint) {
    std::set<std::string> seen;
    for (int i = 0; i < 4; ++i) {
      if (!ts_.same_line(keyword)) {
        ts_.fail(keyword.where,
                 "order needs 4 steps, a permutation of t r1 r2 r3; found " + std::to_string(i));
      }
      const Token& step = ts_.next("a step of the order (t, r1, r2 or r3)");
      JointStep s;
      if (step.text == "t")
        s = JointStep::Translation;
      else if (step.text == "r1")
        s = JointStep::Rotation1;
      else if (step.text == "r2")
        s = JointStep::Rotation2;
      else if (step.text == "r3")
        s = JointStep::Rotation3;
      else {
        ts_.fail(step.where,
                 "order must be a permutation of t r1 r2 r3; found '" + step.text + "'");
      }
      if (!seen.insert(step.text).second) {
        ts_.fail(step.where, "order names '" + step.text + "' twice");
      }
      joint.order[i] = s;
    }
  }

  void parse_axis(const Token& keyword, Eigen::Vector3d& axis) {
    for (int i = 0; i < 3; ++i) axis[i] = ts_.next_number("an axis component");
    const double length = axis.norm();
    if (!(length > 1e-12)) ts_.fail(keyword.where, keyword.text + " has zero length");
    // An axis written as unit length stays bit-for-bit as written, so that files
    // read back exactly; others (Appendix B's 0.781 0.600 -0.120) are normalised.
    if (std::abs(length - 1.0) > 1e-13) axis /= length;
  }

  // `tx constant v`, `r1 function f1(q)`, a sum of several of them, or in the 1990
  // dialect the same preceded by the number of terms: `tx 2 constant 1.0 function f2(q)`.
  void parse_dof(const Token& keyword, int dof, Joint& joint) {
    Dof& target = joint.dofs[dof];
    const int joint_index = static_cast<int>(model().joints.size());
    int count = -1;
    double probe;
    if (TokenStream::parse_number(ts_.peek("a term count or 'constant' or 'function'").text,
                                  probe)) {
      count = ts_.next_count("the number of terms", 16);
    }
    for (int i = 0;
         count < 0 ? i == 0 || ts_.next_is("constant") || ts_.next_is("function") : i < count;
         ++i) {
      // The next line's keyword where a term should be: the term (or a counted one) is missing.
      if (!ts_.at_end() && !ts_.next_is("constant") && !ts_.next_is("function") &&
          !ts_.same_line(keyword)) {
        if (count > 0) {
          ts_.fail(keyword.where, keyword.text + " declares " + std::to_string(count) +
                                      " terms but gives " + std::to_string(i));
        }
        ts_.fail(keyword.where,
                 keyword.text + " needs 'constant VALUE' or 'function fN(coordinate)'");
      }
      const Token& kind = ts_.next("'constant' or 'function'");
      if (kind.text == "constant") {
        target.terms.push_back(DofTerm::make_constant(ts_.next_number("the constant")));
      } else if (kind.text == "function") {
        const Token& function = ts_.next("a function name");
        ts_.expect("(");
        const Token& coordinate = ts_.next("a coordinate name");
        ts_.expect(")");
        target.terms.push_back(DofTerm::make_function(-1, -1));
        pending_terms_.push_back({joint_index,
                                  dof,
                                  target.terms.size() - 1,
                                  {function.text, function.where},
                                  {coordinate.text, coordinate.where}});
      } else {
        ts_.fail(kind.where, keyword.text +
                                 " needs 'constant VALUE' or 'function fN(coordinate)'"
                                 ", found '" +
                                 kind.text + "'");
      }
    }
  }

  // ---- wrap objects ------------------------------------------------------------

  // `beginwrapobject NAME` ... `endwrapobject`: SIMM's keywords, one per line, in any
  // order (docs/formats.md). Sizes and defaults are SIMM's; rotations are degrees.
  void parse_wrap_object(const Token& keyword) {
    const Token name = block_name(keyword, "a wrap object name");
    check_unique(wrap_names_, name, "wrap object");
    WrapObject wrap;
    wrap.name = name.text;
    // SIMM's defaults (initwrapobject): a sphere; radii 0.05 0.1 0.05; height 0.1.
    wrap.shape = WrapShape::Sphere;
    wrap.radius = 0.05;
    wrap.dimensions = Eigen::Vector3d(0.05, 0.1, 0.05);
    wrap.inner_radius = 0.05;
    wrap.outer_radius = 0.1;
    wrap.length = 0.1;
    PendingWrap pending;
    std::vector<double> radius;
    SourceLocation radius_where, height_where, rotation_where;
    enum class Rotation { None, Body, Space, AxisAngle } rotation = Rotation::None;
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();  // degrees, as written
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();   // SIMM's default rotation axis
    double angle = 0.0;                                // degrees
    const std::string what = "wrap object " + wrap.name;
    auto rotation_form = [&](const Token& t, Rotation form) {
      if (rotation != Rotation::None && !(rotation == Rotation::AxisAngle && form == rotation)) {
        ts_.fail(t.where, what + ": its rotation is given twice (at " + rotation_where.to_string() +
                              "); give one of xyz_body_rotation, xyz_space_rotation, or "
                              "rotationaxis with rotationangle");
      }
      rotation = form;
      rotation_where = t.where;
    };
    auto three_numbers = [&](const char* expected) {
      Eigen::Vector3d v;
      for (int i = 0; i < 3; ++i) v[i] = ts_.next_number(expected);
      return v;
    };
    std::set<std::string> seen;
    for (;;) {
      const Token& t = ts_.next("'endwrapobject'");
      if (t.text == "endwrapobject") break;
      const bool repeatable = t.text == "rotationaxis" || t.text == "rotationangle";
      if (!repeatable && !seen.insert(t.text).second && t.text.rfind("begin", 0) != 0 &&
          t.text.rfind("end", 0) != 0) {
        ts_.fail(t.where, "'" + t.text + "' given twice in " + what);
      }
      if (t.text == "wraptype") {
        const Token& type = ts_.next("a wrap type");
        if (!parse_wrap_shape(type.text, wrap.shape)) {
          ts_.fail(type.where, what + ": unknown wraptype '" + type.text +
                                   "' (sphere, cylinder, ellipsoid or torus)");
        }
      } else if (t.text == "segment") {
        if (!ts_.same_line(t)) ts_.fail(t.where, "'segment' needs a segment name");
        const Token& segment = ts_.next("a segment name");
        pending.segment = {segment.text, segment.where};
      } else if (t.text == "active") {
        wrap.active = parse_yes_no("active");
      } else if (t.text == "visible") {
        wrap.visible = parse_yes_no("visible");
      } else if (t.text == "show_wrap_pts") {
        parse_yes_no("show_wrap_pts");  // SIMM's display of the tangent points only
      } else if (t.text == "wrapmethod") {
        const Token& method = ts_.next("a wrap method");
        if (!parse_wrap_method(method.text, wrap.method)) {
          ts_.fail(method.where,
                   what + ": unknown wrapmethod '" + method.text + "' (hybrid, midpoint or axial)");
        }
      } else if (t.text == "rotation") {
        ts_.fail(t.where, what + ": SIMM renamed 'rotation' to 'xyz_body_rotation' (degrees)");
      } else if (t.text == "xyz_body_rotation") {
        rotation_form(t, Rotation::Body);
        angles = three_numbers("a rotation angle (degrees)");
      } else if (t.text == "xyz_space_rotation") {
        rotation_form(t, Rotation::Space);
        angles = three_numbers("a rotation angle (degrees)");
      } else if (t.text == "rotationaxis") {
        rotation_form(t, Rotation::AxisAngle);
        axis = three_numbers("a component of the rotation axis");
        if (!(axis.norm() > 1e-12)) ts_.fail(t.where, what + ": the rotation axis has zero length");
      } else if (t.text == "rotationangle") {
        rotation_form(t, Rotation::AxisAngle);
        angle = ts_.next_number("the rotation angle (degrees)");
      } else if (t.text == "translation" || t.text == "translate") {
        wrap.translation = three_numbers("a translation component");
      } else if (t.text == "radius") {
        radius_where = t.where;
        radius.push_back(ts_.next_number("a radius"));
        double number;
        while (ts_.same_line(t) && TokenStream::parse_number(ts_.peek("").text, number)) {
          radius.push_back(ts_.next_number("a radius"));
        }
      } else if (t.text == "height") {
        height_where = t.where;
        const Token& value = ts_.peek("the cylinder's height");
        wrap.length = ts_.next_number("the cylinder's height");
        if (!(wrap.length > 0)) {
          ts_.fail(value.where, what + ": the height must be > 0, found " + value.text);
        }
      } else if (t.text == "quadrant") {
        const Token& quadrant = ts_.next("a quadrant");
        if (!parse_wrap_quadrant(quadrant.text, wrap.quadrant)) {
          ts_.fail(quadrant.where, what + ": unknown quadrant '" + quadrant.text +
                                       "' (none, full, x, -x, y, -y, z or -z)");
        }
      } else if (t.text.rfind("begin", 0) == 0 || t.text.rfind("end", 0) == 0) {
        ts_.fail(t.where, "'" + t.text + "' inside " + what + ": 'endwrapobject' is missing");
      } else {
        ts_.fail(t.where, "unknown keyword '" + t.text + "' in " + what);
      }
    }
    if (pending.segment.name.empty()) ts_.fail(name.where, what + " names no segment");
    if (!radius.empty()) {
      const std::size_t expected = wrap.shape == WrapShape::Ellipsoid ? 3
                                   : wrap.shape == WrapShape::Torus   ? 2
                                                                      : 1;
      if (radius.size() != expected) {
        const char* form = wrap.shape == WrapShape::Ellipsoid ? "three numbers (x, y, z)"
                           : wrap.shape == WrapShape::Torus   ? "two numbers (inner, outer)"
                                                              : "one number";
        const char* article = wrap.shape == WrapShape::Ellipsoid ? "an " : "a ";
        ts_.fail(radius_where, what + ": " + article + to_string(wrap.shape) + "'s radius is " +
                                   form + ", found " + std::to_string(radius.size()));
      }
      switch (wrap.shape) {
        case WrapShape::Sphere:
        case WrapShape::Cylinder:
          wrap.radius = radius[0];
          break;
        case WrapShape::Ellipsoid:
          wrap.dimensions = Eigen::Vector3d(radius[0], radius[1], radius[2]);
          break;
        case WrapShape::Torus:
          wrap.inner_radius = radius[0];
          wrap.outer_radius = radius[1];
          break;
      }
    }
    if (wrap.shape != WrapShape::Cylinder && height_where.line > 0) {
      result_.warnings.push_back(height_where.to_string() + ": warning: " + what + " is a " +
                                 to_string(wrap.shape) + "; its height is not used");
    }
    const double per_degree = radians_to_degrees(1.0);
    switch (rotation) {
      case Rotation::None:
        break;
      case Rotation::Body:
        // Kept as written (no matrix in between), so that it reads back bit for bit.
        for (int i = 0; i < 3; ++i)
          wrap.xyz_body_rotation[i] = from_file_units(angles[i], per_degree);
        break;
      case Rotation::Space: {
        // Space-fixed x, then y, then z: R = Rz(c) Ry(b) Rx(a).
        const Eigen::Matrix3d r =
            (Eigen::AngleAxisd(degrees_to_radians(angles.z()), Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(degrees_to_radians(angles.y()), Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(degrees_to_radians(angles.x()), Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
        wrap.xyz_body_rotation = body_xyz_angles(r);
        break;
      }
      case Rotation::AxisAngle:
        wrap.xyz_body_rotation = body_xyz_angles(
            Eigen::AngleAxisd(degrees_to_radians(angle), axis.normalized()).toRotationMatrix());
        break;
    }
    if (const std::string problem = wrap_object_problem(wrap); !problem.empty()) {
      ts_.fail(radius_where.line > 0 ? radius_where : name.where, what + ": " + problem);
    }
    model().wrap_objects.push_back(std::move(wrap));
    pending_wraps_.push_back(std::move(pending));
  }

  // ---- functions -------------------------------------------------------------

  void parse_function(const Token& keyword, FunctionKind kind) {
    const Token name = block_name(keyword, "a function name");
    check_unique(function_names_, name, "function");
    const std::string end = "end" + keyword.text.substr(5);
    const std::string expected_end = "'" + end + "'";
    std::vector<double> x, y;
    std::vector<SourceLocation> where;
    for (;;) {
      const Token& t = ts_.peek(expected_end.c_str());
      if (t.text == end) {
        ts_.next("");
        break;
      }
      if (t.text != "(") {
        ts_.fail(t.where, "expected a point '(x, y)' or '" + end + "' in function " + name.text +
                              ", found '" + t.text + "'");
      }
      where.push_back(t.where);
      const auto [a, b] = ts_.next_pair("a function point");
      x.push_back(a);
      y.push_back(b);
    }
    if (auto problem = ScalarFunction::find_problem(x, y)) {
      const SourceLocation at = problem->first < where.size() ? where[problem->first] : name.where;
      ts_.fail(at, "function " + name.text + ": " + problem->second);
    }
    model().functions.push_back({name.text, ScalarFunction(kind, std::move(x), std::move(y))});
    function_where_.push_back(name.where);
  }

  // ---- resolution and units --------------------------------------------------

  int resolve_segment(const NameReference& ref) {
    const int index = model().find_segment(ref.name);
    if (index < 0) ts_.fail(ref.where, "unknown segment '" + ref.name + "'");
    return index;
  }

  void resolve_joints() {
    for (std::size_t j = 0; j < pending_joints_.size(); ++j) {
      Joint& joint = model().joints[j];
      joint.parent = resolve_segment(pending_joints_[j].parent);
      joint.child = resolve_segment(pending_joints_[j].child);
      if (joint.parent == joint.child) {
        ts_.fail(pending_joints_[j].child.where, "joint " + joint.name + " connects segment " +
                                                     pending_joints_[j].child.name + " to itself");
      }
    }
  }

  void resolve_wraps() {
    for (std::size_t w = 0; w < pending_wraps_.size(); ++w) {
      model().wrap_objects[w].segment = resolve_segment(pending_wraps_[w].segment);
    }
  }

  void resolve_terms() {
    for (const PendingTerm& p : pending_terms_) {
      const int function = model().find_function(p.function.name);
      if (function < 0) ts_.fail(p.function.where, "undefined function '" + p.function.name + "'");
      const int coordinate = model().find_coordinate(p.coordinate.name);
      if (coordinate < 0) {
        ts_.fail(p.coordinate.where, "undefined coordinate '" + p.coordinate.name + "'");
      }
      DofTerm& term = model().joints[p.joint].dofs[p.dof].terms[p.term];
      term.function = function;
      term.coordinate = coordinate;
    }
  }

  void assign_coordinate_kinds() {
    const std::size_t n = model().coordinates.size();
    std::vector<bool> drives_rotation(n, false), drives_translation(n, false);
    for (const PendingTerm& p : pending_terms_) {
      const int c = model().find_coordinate(p.coordinate.name);
      (Joint::is_rotation(p.dof) ? drives_rotation : drives_translation)[c] = true;
    }
    for (std::size_t c = 0; c < n; ++c) {
      model().coordinates[c].kind = drives_translation[c] && !drives_rotation[c]
                                        ? CoordinateKind::Translational
                                        : CoordinateKind::Rotational;
    }
  }

  void convert_units() {
    // Coordinates: ranges and defaults are degrees in both dialects when rotational.
    for (std::size_t c = 0; c < model().coordinates.size(); ++c) {
      Coordinate& coordinate = model().coordinates[c];
      const RawCoordinate& raw = raw_coordinates_[c];
      const double per_si =
          coordinate.kind == CoordinateKind::Rotational ? radians_to_degrees(1.0) : 1.0;
      coordinate.range_min = from_file_units(raw.range_min, per_si);
      coordinate.range_max = from_file_units(raw.range_max, per_si);
      coordinate.default_value = raw.has_default ? from_file_units(raw.default_value, per_si) : 0.0;
      if (raw.has_default && (raw.default_value < raw.range_min - 1e-9 * std::abs(raw.range_min) ||
                              raw.default_value > raw.range_max + 1e-9 * std::abs(raw.range_max))) {
        result_.warnings.push_back(raw.where.to_string() + ": warning: the default value of " +
                                   coordinate.name + " lies outside its range");
      }
    }
    check_function_units();
    if (dialect_ == Dialect::Simm1990) return;  // functions and constants already SI

    const std::vector<FunctionUnits> units = later_dialect_function_units(model());
    for (std::size_t f = 0; f < model().functions.size(); ++f) {
      ScalarFunction& curve = model().functions[f].curve;
      std::vector<double> x = curve.x(), y = curve.y();
      for (double& v : x) v = from_file_units(v, units[f].x_scale);
      for (double& v : y) v = from_file_units(v, units[f].y_scale);
      // Points valid in degrees can collapse or overflow in radians (denormal steps).
      if (auto problem = ScalarFunction::find_problem(x, y)) {
        ts_.fail(function_where_[f], "function " + model().functions[f].name +
                                         ", converted from degrees to radians: " + problem->second);
      }
      curve.set_points(std::move(x), std::move(y));
    }
    for (Joint& joint : model().joints) {
      for (int dof = kR1; dof <= kR3; ++dof) {
        for (DofTerm& term : joint.dofs[dof].terms) {
          if (term.kind == DofTerm::Kind::Constant)
            term.constant = degrees_to_radians(term.constant);
        }
      }
    }
  }

  // A function's units come from its uses, so every use must agree.
  void check_function_units() {
    std::map<int, std::pair<bool, bool>> first_use;  // function -> (rotational x, rotation y)
    for (const PendingTerm& p : pending_terms_) {
      const int f = model().find_function(p.function.name);
      const int c = model().find_coordinate(p.coordinate.name);
      const bool x_rotational = model().coordinates[c].kind == CoordinateKind::Rotational;
      const bool y_rotation = Joint::is_rotation(p.dof);
      auto [it, inserted] = first_use.emplace(f, std::make_pair(x_rotational, y_rotation));
      if (inserted) continue;
      if (it->second.second != y_rotation) {
        ts_.fail(p.function.where, "function " + p.function.name +
                                       " drives both a rotation and a translation; its units "
                                       "would be ambiguous (define one function for each)");
      }
      if (it->second.first != x_rotational) {
        ts_.fail(p.function.where, "function " + p.function.name +
                                       " is used with both rotational and translational "
                                       "coordinates; its units would be ambiguous");
      }
    }
  }

  Dialect dialect_;
  TokenStream ts_;
  JointFileResult result_;
  int declared_file_count_ = 0;
  std::map<std::string, SourceLocation> segment_names_, coordinate_names_, joint_names_,
      function_names_, marker_names_, wrap_names_;
  std::vector<PendingWrap> pending_wraps_;
  std::vector<SourceLocation> function_where_;
  std::vector<RawCoordinate> raw_coordinates_;
  std::vector<PendingJoint> pending_joints_;
  std::vector<PendingTerm> pending_terms_;
};

}  // namespace

std::vector<FunctionUnits> later_dialect_function_units(const Model& model) {
  std::vector<FunctionUnits> units(model.functions.size());
  for (const Joint& joint : model.joints) {
    for (int dof = 0; dof < kDofCount; ++dof) {
      for (const DofTerm& term : joint.dofs[dof].terms) {
        if (term.kind != DofTerm::Kind::Function) continue;
        FunctionUnits& u = units[term.function];
        u.x_scale = model.coordinates[term.coordinate].kind == CoordinateKind::Rotational
                        ? radians_to_degrees(1.0)
                        : 1.0;
        u.y_scale = Joint::is_rotation(dof) ? radians_to_degrees(1.0) : 1.0;
      }
    }
  }
  // A moving path point's function (`fN(GC)` in the muscle file): x in the
  // coordinate's units, y a length.
  for (const Muscle& muscle : model.muscles) {
    for (const PathPoint& point : muscle.points) {
      for (const auto& motion : point.moving) {
        if (!motion) continue;
        units[motion->function].x_scale =
            model.coordinates[motion->coordinate].kind == CoordinateKind::Rotational
                ? radians_to_degrees(1.0)
                : 1.0;
      }
    }
  }
  return units;
}

JointFileResult parse_joint_tokens(std::vector<Token> tokens, const std::string& file_name,
                                   const ReadOptions& options) {
  return JointFileParser(std::move(tokens), file_name, options).parse();
}

JointFileResult read_joint_file(const std::string& path, const ReadOptions& options) {
  PreprocessorOptions pre;
  pre.include_paths = options.include_paths;
  Preprocessor preprocessor(pre);
  std::vector<Token> tokens = preprocessor.tokenize_file(path);
  if (tokens.empty()) throw ParseError({path, 0, 0}, "the joint file defines nothing");
  return parse_joint_tokens(std::move(tokens), path, options);
}

}  // namespace reconsim
