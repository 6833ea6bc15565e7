#include "reconsim/model/ModelCompare.h"

#include <cmath>
#include <sstream>

namespace reconsim {

namespace {

class Comparer {
 public:
  Comparer(const Model& a, const Model& b, const CompareOptions& options)
      : a_(a), b_(b), options_(options) {}

  std::vector<std::string> run() {
    text("name", a_.name, b_.name);
    count("segments", a_.segments.size(), b_.segments.size());
    for (std::size_t i = 0; i < std::min(a_.segments.size(), b_.segments.size()); ++i) {
      const std::string where = "segment " + a_.segments[i].name;
      text(where + " name", mapped(a_.segments[i].name), b_.segments[i].name);
      if (options_.compare_bone_files && a_.segments[i].bone_files != b_.segments[i].bone_files) {
        differ(where + ": bone files differ");
      }
      if (options_.compare_bone_files) bone_scales(where, a_.segments[i], b_.segments[i]);
      if (options_.compare_markers) markers(where, a_.segments[i], b_.segments[i]);
    }
    count("wrap objects", a_.wrap_objects.size(), b_.wrap_objects.size());
    for (std::size_t i = 0; i < std::min(a_.wrap_objects.size(), b_.wrap_objects.size()); ++i) {
      wrap_object(a_.wrap_objects[i], b_.wrap_objects[i]);
    }
    if (options_.compare_made_bones) made_bones();
    count("coordinates", a_.coordinates.size(), b_.coordinates.size());
    for (std::size_t i = 0; i < std::min(a_.coordinates.size(), b_.coordinates.size()); ++i) {
      coordinate(a_.coordinates[i], b_.coordinates[i]);
    }
    count("functions", a_.functions.size(), b_.functions.size());
    for (std::size_t i = 0; i < std::min(a_.functions.size(), b_.functions.size()); ++i) {
      const std::string where = "function " + a_.functions[i].name;
      text(where + " name", a_.functions[i].name, b_.functions[i].name);
      function(where, a_.functions[i].curve, b_.functions[i].curve);
    }
    count("joints", a_.joints.size(), b_.joints.size());
    for (std::size_t i = 0; i < std::min(a_.joints.size(), b_.joints.size()); ++i) {
      joint(a_.joints[i], b_.joints[i]);
    }
    if (a_.default_muscle.has_value() != b_.default_muscle.has_value()) {
      differ("only one model has a default muscle");
    } else if (a_.default_muscle) {
      muscle(*a_.default_muscle, *b_.default_muscle);
    }
    count("muscles", a_.muscles.size(), b_.muscles.size());
    for (std::size_t i = 0; i < std::min(a_.muscles.size(), b_.muscles.size()); ++i) {
      muscle(a_.muscles[i], b_.muscles[i]);
    }
    count("groups", a_.groups.size(), b_.groups.size());
    for (std::size_t i = 0; i < std::min(a_.groups.size(), b_.groups.size()); ++i) {
      text("group name", a_.groups[i].name, b_.groups[i].name);
      if (a_.groups[i].muscles != b_.groups[i].muscles) {
        differ("group " + a_.groups[i].name + ": members differ");
      }
    }
    return std::move(differences_);
  }

 private:
  std::string mapped(const std::string& name) const {
    auto it = options_.renamed.find(name);
    return it == options_.renamed.end() ? name : it->second;
  }

  void differ(const std::string& message) { differences_.push_back(message); }

  void text(const std::string& what, const std::string& x, const std::string& y) {
    if (x != y) differ(what + ": '" + x + "' vs '" + y + "'");
  }
  void count(const std::string& what, std::size_t x, std::size_t y) {
    if (x != y) differ("number of " + what + ": " + std::to_string(x) + " vs " + std::to_string(y));
  }
  void number(const std::string& what, double x, double y) {
    const double tolerance = options_.relative_tolerance * std::max(std::abs(x), std::abs(y)) +
                             options_.absolute_tolerance;
    if (x == y || std::abs(x - y) <= tolerance) return;
    std::ostringstream message;
    message.precision(17);
    message << what << ": " << x << " vs " << y;
    differ(message.str());
  }
  void flag(const std::string& what, bool x, bool y) {
    if (x != y) differ(what + ": " + (x ? "yes" : "no") + " vs " + (y ? "yes" : "no"));
  }

  void markers(const std::string& where, const Segment& x, const Segment& y) {
    count(where + " markers", x.markers.size(), y.markers.size());
    for (std::size_t k = 0; k < std::min(x.markers.size(), y.markers.size()); ++k) {
      const Marker& mx = x.markers[k];
      const Marker& my = y.markers[k];
      const std::string mw = where + " marker " + mx.name;
      text(mw + " name", mx.name, my.name);
      for (int c = 0; c < 3; ++c) number(mw + " " + "xyz"[c], mx.position[c], my.position[c]);
      number(mw + " weight", mx.weight, my.weight);
      flag(mw + " fixed", mx.fixed, my.fixed);
      flag(mw + " hidden", mx.hidden, my.hidden);
    }
  }

  void bone_scales(const std::string& where, const Segment& x, const Segment& y) {
    for (std::size_t k = 0; k < std::min(x.bone_files.size(), y.bone_files.size()); ++k) {
      for (int c = 0; c < 3; ++c) {
        number(where + " bone " + x.bone_files[k] + " scale " + "xyz"[c], x.bone_scale(k)[c],
               y.bone_scale(k)[c]);
      }
    }
  }

  // The sizes a shape does not use are not compared: no file holds them.
  void wrap_object(const WrapObject& x, const WrapObject& y) {
    const std::string where = "wrap object " + x.name;
    text(where + " name", x.name, y.name);
    text(where + " shape", to_string(x.shape), to_string(y.shape));
    if (x.segment >= 0 && y.segment >= 0) {
      text(where + " segment", mapped(a_.segments[x.segment].name), b_.segments[y.segment].name);
    } else if (x.segment != y.segment) {
      differ(where + ": on no segment in one model");
    }
    for (int c = 0; c < 3; ++c) {
      number(where + " translation " + "xyz"[c], x.translation[c], y.translation[c]);
      number(where + " xyz_body_rotation " + "xyz"[c], x.xyz_body_rotation[c],
             y.xyz_body_rotation[c]);
    }
    if (x.shape == y.shape) {
      switch (x.shape) {
        case WrapShape::Sphere:
          number(where + " radius", x.radius, y.radius);
          break;
        case WrapShape::Cylinder:
          number(where + " radius", x.radius, y.radius);
          number(where + " length", x.length, y.length);
          break;
        case WrapShape::Ellipsoid:
          for (int c = 0; c < 3; ++c) {
            number(where + " dimensions " + "xyz"[c], x.dimensions[c], y.dimensions[c]);
          }
          break;
        case WrapShape::Torus:
          number(where + " inner_radius", x.inner_radius, y.inner_radius);
          number(where + " outer_radius", x.outer_radius, y.outer_radius);
          break;
      }
    }
    text(where + " quadrant", to_string(x.quadrant), to_string(y.quadrant));
    flag(where + " active", x.active, y.active);
    if (options_.compare_wrap_display) {
      text(where + " method", to_string(x.method), to_string(y.method));
      flag(where + " visible", x.visible, y.visible);
    }
  }

  std::string wrap_name(const Model& m, int object) const {
    return object >= 0 && object < static_cast<int>(m.wrap_objects.size())
               ? m.wrap_objects[object].name
               : "(none)";
  }

  void muscle_wraps(const std::string& where, const Muscle& x, const Muscle& y) {
    count(where + " wraps", x.wraps.size(), y.wraps.size());
    for (std::size_t w = 0; w < std::min(x.wraps.size(), y.wraps.size()); ++w) {
      const std::string ww = where + " wrap " + std::to_string(w + 1);
      text(ww + " object", wrap_name(a_, x.wraps[w].object), wrap_name(b_, y.wraps[w].object));
      text(ww + " method", to_string(x.wraps[w].method), to_string(y.wraps[w].method));
      if (x.wraps[w].first != y.wraps[w].first) {
        differ(ww + " range start: " + std::to_string(x.wraps[w].first) + " vs " +
               std::to_string(y.wraps[w].first));
      }
      if (x.wraps[w].last != y.wraps[w].last) {
        differ(ww + " range end: " + std::to_string(x.wraps[w].last) + " vs " +
               std::to_string(y.wraps[w].last));
      }
    }
  }

  bool near(double x, double y) const {
    const double tolerance = options_.relative_tolerance * std::max(std::abs(x), std::abs(y)) +
                             options_.absolute_tolerance;
    return x == y || std::abs(x - y) <= tolerance;
  }
  bool near(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& y) const {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        if (!near(x[i][c], y[i][c])) return false;
      }
    }
    return true;
  }

  // One line per bone: a mesh has thousands of numbers, and which one differs says little.
  void made_bones() {
    for (const auto& [name, mesh] : a_.made_bones) {
      const auto other = b_.made_bones.find(name);
      if (other == b_.made_bones.end()) {
        differ("made bone " + name + " is only in the first model");
        continue;
      }
      const BoneMesh* x = mesh.get();
      const BoneMesh* y = other->second.get();
      if (x == y) continue;
      if (!x || !y || x->polygons != y->polygons || !near(x->vertices, y->vertices) ||
          !near(x->normals, y->normals)) {
        differ("made bone " + name + " differs");
      }
    }
    for (const auto& [name, mesh] : b_.made_bones) {
      if (!a_.made_bones.count(name)) differ("made bone " + name + " is only in the second model");
    }
  }

  void coordinate(const Coordinate& x, const Coordinate& y) {
    const std::string where = "coordinate " + x.name;
    text(where + " name", mapped(x.name), y.name);
    flag(where + " rotational", x.kind == CoordinateKind::Rotational,
         y.kind == CoordinateKind::Rotational);
    number(where + " range_min", x.range_min, y.range_min);
    number(where + " range_max", x.range_max, y.range_max);
    number(where + " default_value", x.default_value, y.default_value);
    flag(where + " clamped", x.clamped, y.clamped);
    flag(where + " locked", x.locked, y.locked);
    if (x.keys != y.keys) differ(where + ": keys differ");
  }

  void function(const std::string& where, const ScalarFunction& x, const ScalarFunction& y) {
    if (x.kind() != y.kind()) differ(where + ": kinds differ");
    count(where + " points", x.size(), y.size());
    for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) {
      number(where + " x[" + std::to_string(k) + "]", x.x()[k], y.x()[k]);
      number(where + " y[" + std::to_string(k) + "]", x.y()[k], y.y()[k]);
    }
  }

  void joint(const Joint& x, const Joint& y) {
    const std::string where = "joint " + x.name;
    text(where + " name", x.name, y.name);
    text(where + " parent", mapped(a_.segments[x.parent].name), b_.segments[y.parent].name);
    text(where + " child", mapped(a_.segments[x.child].name), b_.segments[y.child].name);
    if (x.order != y.order) differ(where + ": order differs");
    for (int axis = 0; axis < 3; ++axis) {
      for (int c = 0; c < 3; ++c) {
        number(where + " axis" + std::to_string(axis + 1), x.axes[axis][c], y.axes[axis][c]);
      }
    }
    for (int dof = 0; dof < kDofCount; ++dof) {
      const std::string d = where + " " + dof_name(dof);
      const auto& tx = x.dofs[dof].terms;
      const auto& ty = y.dofs[dof].terms;
      count(d + " terms", tx.size(), ty.size());
      for (std::size_t t = 0; t < std::min(tx.size(), ty.size()); ++t) {
        if (tx[t].kind != ty[t].kind) {
          differ(d + ": a constant in one model, a function in the other");
        } else if (tx[t].kind == DofTerm::Kind::Constant) {
          number(d + " constant", tx[t].constant, ty[t].constant);
        } else {
          text(d + " function", a_.functions[tx[t].function].name,
               b_.functions[ty[t].function].name);
          text(d + " coordinate", mapped(a_.coordinates[tx[t].coordinate].name),
               b_.coordinates[ty[t].coordinate].name);
        }
      }
    }
  }

  void muscle(const Muscle& x, const Muscle& y) {
    const std::string where = "muscle " + x.name;
    text(where + " name", x.name, y.name);
    count(where + " points", x.points.size(), y.points.size());
    for (std::size_t p = 0; p < std::min(x.points.size(), y.points.size()); ++p) {
      const PathPoint& px = x.points[p];
      const PathPoint& py = y.points[p];
      const std::string pw = where + " point " + std::to_string(p + 1);
      for (int c = 0; c < 3; ++c) number(pw, px.position[c], py.position[c]);
      text(pw + " segment", mapped(a_.segments[px.segment].name), b_.segments[py.segment].name);
      count(pw + " ranges", px.ranges.size(), py.ranges.size());
      for (std::size_t r = 0; r < std::min(px.ranges.size(), py.ranges.size()); ++r) {
        text(pw + " range coordinate", mapped(a_.coordinates[px.ranges[r].coordinate].name),
             b_.coordinates[py.ranges[r].coordinate].name);
        number(pw + " range min", px.ranges[r].min, py.ranges[r].min);
        number(pw + " range max", px.ranges[r].max, py.ranges[r].max);
      }
      // A moving point's functions are compared by name, like a joint's (the
      // functions themselves are compared with the model's functions).
      for (int axis = 0; axis < 3; ++axis) {
        const auto& mx = px.moving[axis];
        const auto& my = py.moving[axis];
        const std::string mw = pw + " " + "xyz"[axis] + " motion";
        if (mx.has_value() != my.has_value()) {
          differ(mw + ": " + (mx ? "moving" : "fixed") + " vs " + (my ? "moving" : "fixed"));
        } else if (mx) {
          text(mw + " function", a_.functions[mx->function].name, b_.functions[my->function].name);
          text(mw + " coordinate", mapped(a_.coordinates[mx->coordinate].name),
               b_.coordinates[my->coordinate].name);
        }
      }
    }
    if (x.groups != y.groups) differ(where + ": groups differ");
    muscle_wraps(where, x, y);
    flag(where + " tenotomized", x.tenotomized, y.tenotomized);
    for (int p = 0; p < kMuscleParameterCount; ++p) {
      const auto parameter = static_cast<MuscleParameter>(p);
      const auto& vx = x.parameter(parameter);
      const auto& vy = y.parameter(parameter);
      const std::string pw = where + " " + to_string(parameter);
      if (vx.has_value() != vy.has_value()) {
        differ(pw + ": set in one model, inherited in the other");
      } else if (vx) {
        number(pw, *vx, *vy);
      }
    }
    for (int c = 0; c < kMuscleCurveCount; ++c) {
      const auto curve = static_cast<MuscleCurve>(c);
      const auto& cx = x.curve(curve);
      const auto& cy = y.curve(curve);
      const std::string cw = where + " " + to_string(curve) + " curve";
      if (cx.has_value() != cy.has_value()) {
        differ(cw + ": set in one model, inherited in the other");
      } else if (cx) {
        function(cw, *cx, *cy);
      }
    }
    count(where + " extra parameters", x.extra_parameters.size(), y.extra_parameters.size());
    for (std::size_t e = 0; e < std::min(x.extra_parameters.size(), y.extra_parameters.size());
         ++e) {
      text(where + " extra parameter", x.extra_parameters[e].first, y.extra_parameters[e].first);
      number(where + " " + x.extra_parameters[e].first, x.extra_parameters[e].second,
             y.extra_parameters[e].second);
    }
  }

  const Model& a_;
  const Model& b_;
  const CompareOptions& options_;
  std::vector<std::string> differences_;
};

}  // namespace

std::vector<std::string> compare_models(const Model& a, const Model& b,
                                        const CompareOptions& options) {
  return Comparer(a, b, options).run();
}

}  // namespace reconsim
