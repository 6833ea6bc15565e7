#include "reconsim/surgery/Operation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "reconsim/model/NameSuggestion.h"
#include "reconsim/model/Units.h"
#include "reconsim/surgery/Osteotomy.h"

namespace reconsim {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

std::string quoted(const std::string& s) { return lua_quoted(s); }

int muscle_index(const Model& model, const std::string& name) {
  const int m = model.find_muscle(name);
  if (m < 0) fail(unknown_name_message(model, ModelNameKind::Muscle, name));
  return m;
}

int segment_index(const Model& model, const std::string& name) {
  const int s = model.find_segment(name);
  if (s < 0) fail(unknown_name_message(model, ModelNameKind::Segment, name));
  return s;
}

int coordinate_index(const Model& model, const std::string& name) {
  const int c = model.find_coordinate(name);
  if (c < 0) fail(unknown_name_message(model, ModelNameKind::Coordinate, name));
  return c;
}

int joint_index(const Model& model, const std::string& name) {
  const int j = model.find_joint(name);
  if (j < 0) fail("unknown joint '" + name + "'");
  return j;
}

int function_index(const Model& model, const std::string& name) {
  const int f = model.find_function(name);
  if (f < 0) fail("unknown kinematic function '" + name + "'");
  return f;
}

void check_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) fail(what + " is not a finite number");
}

void check_finite(const Eigen::Vector3d& v, const std::string& what) {
  if (!v.allFinite()) fail(what + " is not a finite point");
}

void check_point_index(const Muscle& muscle, int index) {
  if (index < 0 || index >= static_cast<int>(muscle.points.size())) {
    fail("muscle " + muscle.name + " has no point " + std::to_string(index + 1) + " (it has " +
         std::to_string(muscle.points.size()) + ")");
  }
}

bool is_end(const Muscle& muscle, int index) {
  return index == 0 || index + 1 == static_cast<int>(muscle.points.size());
}

std::string lua_vector(const Eigen::Vector3d& v) {
  return "{" + lua_number(v.x()) + ", " + lua_number(v.y()) + ", " + lua_number(v.z()) + "}";
}

bool is_rotational(const Model& model, int coordinate) {
  return model.coordinates[coordinate].kind == CoordinateKind::Rotational;
}

// The new value of a length changed by `amount` in `unit`.
double changed_length(double old, double amount, LengthUnit unit) {
  return unit == LengthUnit::Metres ? old + amount : old * (1.0 + amount / 100.0);
}

void check_parameter(MuscleParameter p, double v) {
  check_finite(v, to_string(p));
  switch (p) {
    case MuscleParameter::MaxForce:  // as the muscle file allows: a muscle may have none
      if (!(v >= 0.0)) fail("max_force must be zero or more (got " + lua_number(v) + ")");
      break;
    case MuscleParameter::OptimalFiberLength:
    case MuscleParameter::TendonSlackLength:
    case MuscleParameter::MaxContractionVelocity:
      if (!(v > 0.0)) fail(std::string(to_string(p)) + " must be positive (got " + lua_number(v) + ")");
      break;
    case MuscleParameter::PennationAngle:
      if (!(v >= 0.0 && v < kPi / 2)) {
        fail("pennation_angle must be in [0, 90) degrees (got " + lua_degrees(v) + ")");
      }
      break;
    case MuscleParameter::Activation:
      if (!(v >= 0.0 && v <= 1.0)) fail("activation must be in [0, 1] (got " + lua_number(v) + ")");
      break;
  }
}

void check_change(const Model& model, const std::string& muscle, MuscleParameter p, double amount,
                  LengthUnit unit) {
  const int m = muscle_index(model, muscle);
  check_finite(amount, "the change");
  const double result = changed_length(model.parameter(m, p), amount, unit);
  if (!(result > 0.0) || !std::isfinite(result)) {
    fail(std::string(to_string(p)) + " of " + muscle + " would become " + lua_number(result) +
         " m; it must stay positive");
  }
}

// For RestoreJoint: the kinematic functions the original joint's dofs use, as
// (index in `model`, index in `original`) pairs, each once. Throws when the joint
// or one of its functions is missing from either model.
std::vector<std::pair<int, int>> restored_functions(const Model& model, const Model& original,
                                                    const std::string& joint) {
  joint_index(model, joint);
  const int j = original.find_joint(joint);
  if (j < 0) fail("joint " + joint + " is not in the original model");
  std::vector<std::pair<int, int>> functions;
  for (const Dof& dof : original.joints[j].dofs) {
    for (const DofTerm& term : dof.terms) {
      if (term.kind != DofTerm::Kind::Function) continue;
      if (term.function < 0 || term.function >= static_cast<int>(original.functions.size())) {
        fail("joint " + joint + " of the original model uses a function that it does not have");
      }
      const std::string& name = original.functions[term.function].name;
      const int current = model.find_function(name);
      if (current < 0) {
        fail("joint " + joint + " uses function " + name + ", which is no longer in the model");
      }
      const std::pair<int, int> pair{current, term.function};
      if (std::find(functions.begin(), functions.end(), pair) == functions.end()) {
        functions.push_back(pair);
      }
    }
  }
  // The joint's own function terms then name functions by index in `model`: the
  // same functions only if the indices agree (operations never add or remove any).
  for (const auto& [current, loaded] : functions) {
    if (current != loaded) fail("the functions of joint " + joint + " have moved since loading");
  }
  return functions;
}

}  // namespace

std::string lua_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      // Three decimal digits always, so that a digit after the escape stays apart.
      char escape[5];
      std::snprintf(escape, sizeof escape, "\\%03u", static_cast<unsigned>(byte));
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// ---------------------------------------------------------------------------
// Numbers

namespace {

// `e_text` as printf's "%.*e" writes it, in the form %g would choose but with every
// digit kept: fixed notation for exponents -5..16 ("4000", "0.0001"), else "1e-07".
std::string friendly(const char* e_text) {
  std::string s = e_text;
  std::string sign;
  if (s[0] == '-') {
    sign = "-";
    s.erase(0, 1);
  }
  const std::size_t e = s.find('e');
  const int exponent = std::atoi(s.c_str() + e + 1);
  std::string digits;
  for (std::size_t i = 0; i < e; ++i) {
    if (s[i] != '.') digits += s[i];
  }
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  if (exponent >= -5 && exponent <= 16) {
    if (exponent < 0) return sign + "0." + std::string(-exponent - 1, '0') + digits;
    const std::size_t integer = static_cast<std::size_t>(exponent) + 1;
    if (digits.size() <= integer) return sign + digits + std::string(integer - digits.size(), '0');
    return sign + digits.substr(0, integer) + "." + digits.substr(integer);
  }
  char exp_text[16];
  std::snprintf(exp_text, sizeof exp_text, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  std::string mantissa = digits.substr(0, 1);
  if (digits.size() > 1) mantissa += "." + digits.substr(1);
  return sign + mantissa + exp_text;
}

// The shortest decimal text of one of `candidates` that `accept` takes.
template <class Accept>
std::string shortest(const std::vector<double>& candidates, Accept accept) {
  char buffer[48];
  for (int precision = 1; precision <= 17; ++precision) {
    for (double c : candidates) {
      std::snprintf(buffer, sizeof buffer, "%.*e", precision - 1, c);
      if (accept(std::strtod(buffer, nullptr))) return friendly(buffer);
    }
  }
  return {};
}

}  // namespace

std::string lua_number(double value) {
  if (std::isnan(value)) return "(0/0)";
  if (std::isinf(value)) return value > 0 ? "math.huge" : "-math.huge";
  if (value == 0.0) return std::signbit(value) ? "-0.0" : "0";
  return shortest({value}, [&](double read) { return read == value; });
}

std::string lua_degrees(double radians) {
  if (!std::isfinite(radians) || radians == 0.0) return lua_number(radians);
  const double exact = radians_to_degrees(radians);
  // Candidates: the conversion and a few doubles either side of it.
  std::vector<double> candidates{exact};
  double below = exact;
  double above = exact;
  for (int k = 0; k < 4; ++k) {
    below = std::nextafter(below, -HUGE_VAL);
    above = std::nextafter(above, HUGE_VAL);
    candidates.push_back(below);
    candidates.push_back(above);
  }
  std::string text =
      shortest(candidates, [&](double read) { return degrees_to_radians(read) == radians; });
  if (text.empty()) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.16e", exact);
    text = friendly(buffer);
  }
  return text;
}

// ---------------------------------------------------------------------------
// Validation

void validate(const Model& model, const Model& original, const Operation& op) {
  std::visit(
      Overloaded{
          [&](const SetMuscleParameter& o) {
            muscle_index(model, o.muscle);
            check_parameter(o.parameter, o.value);
          },
          [&](const ChangeTendonLength& o) {
            check_change(model, o.muscle, MuscleParameter::TendonSlackLength, o.amount, o.unit);
          },
          [&](const ChangeFiberLength& o) {
            check_change(model, o.muscle, MuscleParameter::OptimalFiberLength, o.amount, o.unit);
          },
          [&](const Tenotomy& o) {
            const Muscle& m = model.muscles[muscle_index(model, o.muscle)];
            if (o.cut && m.tenotomized) fail("muscle " + o.muscle + " is already tenotomized");
            if (!o.cut && !m.tenotomized) fail("muscle " + o.muscle + " is not tenotomized");
          },
          [&](const AddPathPoint& o) {
            const Muscle& m = model.muscles[muscle_index(model, o.muscle)];
            if (o.index < 0 || o.index > static_cast<int>(m.points.size())) {
              fail("a point of muscle " + o.muscle + " cannot be added at " +
                   std::to_string(o.index + 1) + " (it has " + std::to_string(m.points.size()) +
                   " points)");
            }
            segment_index(model, o.segment);
            check_finite(o.position, "the new point");
          },
          [&](const MovePathPoint& o) {
            const Muscle& m = model.muscles[muscle_index(model, o.muscle)];
            check_point_index(m, o.index);
            check_finite(o.position, "the point");
          },
          [&](const DeletePathPoint& o) {
            const Muscle& m = model.muscles[muscle_index(model, o.muscle)];
            check_point_index(m, o.index);
            const int n = static_cast<int>(m.points.size());
            if (n <= 2) fail("muscle " + o.muscle + " must keep at least 2 points");
            if ((o.index == 0 && !m.points[1].ranges.empty()) ||
                (o.index == n - 1 && !m.points[n - 2].ranges.empty())) {
              fail("deleting point " + std::to_string(o.index + 1) + " of " + o.muscle +
                   " would end the path at a point with a range");
            }
          },
          [&](const SetPointSegment& o) {
            const Muscle& m = model.muscles[muscle_index(model, o.muscle)];
            check_point_index(m, o.index);
            segment_index(model, o.segment);
          },
          [&](const SetPointRange& o) {
            const Muscle& m = model.muscles[muscle_index(model, o.muscle)];
            check_point_index(m, o.index);
            coordinate_index(model, o.coordinate);
            if (is_end(m, o.index)) {
              fail("point " + std::to_string(o.index + 1) + " of " + o.muscle +
                   " is an end of the path and cannot have a range");
            }
            check_finite(o.min, "the range's minimum");
            check_finite(o.max, "the range's maximum");
            if (!(o.min <= o.max)) fail("a range's minimum must not exceed its maximum");
          },
          [&](const ClearPointRange& o) {
            const Muscle& m = model.muscles[muscle_index(model, o.muscle)];
            check_point_index(m, o.index);
            if (o.coordinate.empty()) return;
            const int c = coordinate_index(model, o.coordinate);
            for (const CoordinateRange& r : m.points[o.index].ranges) {
              if (r.coordinate == c) return;
            }
            fail("point " + std::to_string(o.index + 1) + " of " + o.muscle + " has no range on " +
                 o.coordinate);
          },
          [&](const TendonTransfer& o) {
            const Muscle& m = model.muscles[muscle_index(model, o.muscle)];
            segment_index(model, o.segment);
            const std::size_t count = o.points.empty() ? 1 : o.points.size();
            if (o.positions.size() != count) {
              fail("a transfer needs one position per moved point (" + std::to_string(count) +
                   " points, " + std::to_string(o.positions.size()) + " positions)");
            }
            for (std::size_t i = 0; i < o.points.size(); ++i) {
              check_point_index(m, o.points[i]);
              for (std::size_t k = 0; k < i; ++k) {
                if (o.points[k] == o.points[i]) {
                  fail("point " + std::to_string(o.points[i] + 1) + " is listed twice");
                }
              }
            }
            for (const Eigen::Vector3d& p : o.positions) check_finite(p, "a transferred point");
          },
          [&](const RestoreMuscle& o) {
            muscle_index(model, o.muscle);
            if (original.find_muscle(o.muscle) < 0) {
              fail("muscle " + o.muscle + " is not in the original model");
            }
          },
          [&](const MoveFunctionPoint& o) {
            ScalarFunction f = model.functions[function_index(model, o.function)].curve;
            if (o.index < 0 || o.index >= static_cast<int>(f.size())) {
              fail("function " + o.function + " has no point " + std::to_string(o.index + 1) +
                   " (it has " + std::to_string(f.size()) + ")");
            }
            f.set_point(o.index, o.x, o.y);  // throws std::invalid_argument
          },
          [&](const AddFunctionPoint& o) {
            ScalarFunction f = model.functions[function_index(model, o.function)].curve;
            f.insert_point(o.x, o.y);
          },
          [&](const DeleteFunctionPoint& o) {
            ScalarFunction f = model.functions[function_index(model, o.function)].curve;
            if (o.index < 0 || o.index >= static_cast<int>(f.size())) {
              fail("function " + o.function + " has no point " + std::to_string(o.index + 1) +
                   " (it has " + std::to_string(f.size()) + ")");
            }
            if (f.size() <= 2) fail("function " + o.function + " must keep at least 2 points");
            f.remove_point(o.index);
          },
          [&](const SetJointConstant& o) {
            const Joint& j = model.joints[joint_index(model, o.joint)];
            if (o.dof < 0 || o.dof >= kDofCount) fail("no dof " + std::to_string(o.dof));
            const auto& terms = j.dofs[o.dof].terms;
            if (o.term < 0 || o.term >= static_cast<int>(terms.size())) {
              fail("joint " + o.joint + " " + dof_name(o.dof) + " has no term " +
                   std::to_string(o.term + 1));
            }
            if (terms[o.term].kind != DofTerm::Kind::Constant) {
              fail("joint " + o.joint + " " + dof_name(o.dof) + " term " +
                   std::to_string(o.term + 1) + " is a function, not a constant");
            }
            check_finite(o.value, "the constant");
          },
          [&](const SetJointAxis& o) {
            joint_index(model, o.joint);
            if (o.axis < 0 || o.axis > 2) fail("a joint has axes 1 to 3 (r1, r2, r3)");
            check_finite(o.direction, "the axis");
            const double norm = o.direction.norm();
            if (!(norm > 0.0) || !std::isfinite(norm)) fail("an axis must not be zero");
          },
          [&](const SetCoordinate& o) {
            const Coordinate& c = model.coordinates[coordinate_index(model, o.coordinate)];
            if (!std::isfinite(o.value)) fail("coordinate " + o.coordinate + ": not a finite value");
            if (c.clamped && (o.value < c.range_min || o.value > c.range_max)) {
              const bool degrees = c.kind == CoordinateKind::Rotational;
              auto shown = [&](double v) { return degrees ? lua_degrees(v) : lua_number(v); };
              fail("coordinate " + o.coordinate + " = " + shown(o.value) + " is outside its range [" +
                   shown(c.range_min) + ", " + shown(c.range_max) + "]" +
                   (degrees ? " degrees" : " m"));
            }
          },
          [&](const RemoveMuscle& o) { muscle_index(model, o.muscle); },
          [&](const RestoreJoint& o) { restored_functions(model, original, o.joint); },
          [&](const Osteotomy& o) { plan_osteotomy(model, o); },
      },
      op);
}

// ---------------------------------------------------------------------------
// Applying

ModelPart part_changed_by(const Model& model, const Operation& op) {
  return std::visit(
      Overloaded{
          [&](const MoveFunctionPoint& o) {
            return ModelPart{ModelPart::Kind::Function, model.find_function(o.function)};
          },
          [&](const AddFunctionPoint& o) {
            return ModelPart{ModelPart::Kind::Function, model.find_function(o.function)};
          },
          [&](const DeleteFunctionPoint& o) {
            return ModelPart{ModelPart::Kind::Function, model.find_function(o.function)};
          },
          [&](const SetJointConstant& o) {
            return ModelPart{ModelPart::Kind::Joint, model.find_joint(o.joint)};
          },
          [&](const SetJointAxis& o) {
            return ModelPart{ModelPart::Kind::Joint, model.find_joint(o.joint)};
          },
          [&](const SetCoordinate& o) {
            return ModelPart{ModelPart::Kind::Coordinate, model.find_coordinate(o.coordinate)};
          },
          [&](const RemoveMuscle&) { return ModelPart{ModelPart::Kind::MuscleList, -1}; },
          [&](const RestoreJoint& o) {
            return ModelPart{ModelPart::Kind::Kinematics, model.find_joint(o.joint)};
          },
          [&](const Osteotomy&) { return ModelPart{ModelPart::Kind::Model, -1}; },
          [&](const auto& o) {
            return ModelPart{ModelPart::Kind::Muscle, model.find_muscle(o.muscle)};
          },
      },
      op);
}

void apply_operation(Model& model, const Model& original, const Operation& op) {
  validate(model, original, op);
  // Each edit works on a copy of the part it changes and then replaces it, so that
  // nothing is half done if anything throws.
  std::visit(
      Overloaded{
          [&](const SetMuscleParameter& o) {
            model.muscles[model.find_muscle(o.muscle)].parameter(o.parameter) = o.value;
          },
          [&](const ChangeTendonLength& o) {
            const int m = model.find_muscle(o.muscle);
            const auto p = MuscleParameter::TendonSlackLength;
            model.muscles[m].parameter(p) = changed_length(model.parameter(m, p), o.amount, o.unit);
          },
          [&](const ChangeFiberLength& o) {
            const int m = model.find_muscle(o.muscle);
            const auto p = MuscleParameter::OptimalFiberLength;
            model.muscles[m].parameter(p) = changed_length(model.parameter(m, p), o.amount, o.unit);
          },
          [&](const Tenotomy& o) { model.muscles[model.find_muscle(o.muscle)].tenotomized = o.cut; },
          [&](const AddPathPoint& o) {
            Muscle m = model.muscles[model.find_muscle(o.muscle)];
            PathPoint point;
            point.position = o.position;
            point.segment = model.find_segment(o.segment);
            m.points.insert(m.points.begin() + o.index, point);
            model.muscles[model.find_muscle(o.muscle)] = std::move(m);
          },
          [&](const MovePathPoint& o) {
            model.muscles[model.find_muscle(o.muscle)].points[o.index].position = o.position;
          },
          [&](const DeletePathPoint& o) {
            auto& points = model.muscles[model.find_muscle(o.muscle)].points;
            points.erase(points.begin() + o.index);
          },
          [&](const SetPointSegment& o) {
            model.muscles[model.find_muscle(o.muscle)].points[o.index].segment =
                model.find_segment(o.segment);
          },
          [&](const SetPointRange& o) {
            const int c = model.find_coordinate(o.coordinate);
            auto ranges = model.muscles[model.find_muscle(o.muscle)].points[o.index].ranges;
            bool replaced = false;
            for (CoordinateRange& r : ranges) {
              if (r.coordinate == c) {
                r.min = o.min;
                r.max = o.max;
                replaced = true;
                break;
              }
            }
            if (!replaced) ranges.push_back({c, o.min, o.max});
            model.muscles[model.find_muscle(o.muscle)].points[o.index].ranges = std::move(ranges);
          },
          [&](const ClearPointRange& o) {
            auto& ranges = model.muscles[model.find_muscle(o.muscle)].points[o.index].ranges;
            if (o.coordinate.empty()) {
              ranges.clear();
              return;
            }
            const int c = model.find_coordinate(o.coordinate);
            for (auto it = ranges.begin(); it != ranges.end(); ++it) {
              if (it->coordinate == c) {
                ranges.erase(it);
                return;
              }
            }
          },
          [&](const TendonTransfer& o) {
            Muscle m = model.muscles[model.find_muscle(o.muscle)];
            const int segment = model.find_segment(o.segment);
            std::vector<int> points = o.points;
            if (points.empty()) points.push_back(static_cast<int>(m.points.size()) - 1);
            for (std::size_t i = 0; i < points.size(); ++i) {
              m.points[points[i]].segment = segment;
              m.points[points[i]].position = o.positions[i];
            }
            model.muscles[model.find_muscle(o.muscle)] = std::move(m);
          },
          [&](const RestoreMuscle& o) {
            model.muscles[model.find_muscle(o.muscle)] =
                original.muscles[original.find_muscle(o.muscle)];
          },
          [&](const MoveFunctionPoint& o) {
            model.functions[model.find_function(o.function)].curve.set_point(o.index, o.x, o.y);
          },
          [&](const AddFunctionPoint& o) {
            model.functions[model.find_function(o.function)].curve.insert_point(o.x, o.y);
          },
          [&](const DeleteFunctionPoint& o) {
            model.functions[model.find_function(o.function)].curve.remove_point(o.index);
          },
          [&](const SetJointConstant& o) {
            model.joints[model.find_joint(o.joint)].dofs[o.dof].terms[o.term].constant = o.value;
          },
          [&](const SetJointAxis& o) {
            model.joints[model.find_joint(o.joint)].axes[o.axis] = o.direction.normalized();
          },
          [&](const SetCoordinate& o) {
            model.coordinates[model.find_coordinate(o.coordinate)].default_value = o.value;
          },
          [&](const RemoveMuscle& o) {
            model.muscles.erase(model.muscles.begin() + model.find_muscle(o.muscle));
            model.rebuild_groups();  // groups hold muscle indices
          },
          [&](const RestoreJoint& o) {
            const std::vector<std::pair<int, int>> functions =
                restored_functions(model, original, o.joint);
            model.joints[model.find_joint(o.joint)] = original.joints[original.find_joint(o.joint)];
            for (const auto& [current, loaded] : functions) {
              model.functions[current] = original.functions[loaded];
            }
          },
          [&](const Osteotomy& o) { apply_osteotomy(model, o, plan_osteotomy(model, o)); },
      },
      op);
}

// ---------------------------------------------------------------------------
// Lua text

std::string to_lua(const Model& model, const Operation& op) {
  auto change = [](const char* grow, const char* shrink, const std::string& muscle, double amount,
                   LengthUnit unit) {
    std::string name = amount < 0 || std::signbit(amount) ? shrink : grow;
    if (unit == LengthUnit::Percent) name += "_percent";
    return "m:" + name + "(" + quoted(muscle) + ", " + lua_number(std::abs(amount)) + ")";
  };
  auto index = [](int i) { return std::to_string(i + 1); };
  return std::visit(
      Overloaded{
          [&](const SetMuscleParameter& o) {
            const std::string value = o.parameter == MuscleParameter::PennationAngle
                                          ? lua_degrees(o.value)
                                          : lua_number(o.value);
            return "m:muscle(" + quoted(o.muscle) + ")." + to_string(o.parameter) + " = " + value;
          },
          [&](const ChangeTendonLength& o) {
            return change("lengthen_tendon", "shorten_tendon", o.muscle, o.amount, o.unit);
          },
          [&](const ChangeFiberLength& o) {
            std::string name = "change_fiber_length";
            if (o.unit == LengthUnit::Percent) name += "_percent";
            return "m:" + name + "(" + quoted(o.muscle) + ", " + lua_number(o.amount) + ")";
          },
          [&](const Tenotomy& o) {
            return std::string(o.cut ? "m:tenotomy(" : "m:reverse_tenotomy(") + quoted(o.muscle) +
                   ")";
          },
          [&](const AddPathPoint& o) {
            return "m:add_point(" + quoted(o.muscle) + ", " + index(o.index) +
                   ", {segment = " + quoted(o.segment) + ", point = " + lua_vector(o.position) +
                   "})";
          },
          [&](const MovePathPoint& o) {
            return "m:move_point(" + quoted(o.muscle) + ", " + index(o.index) + ", " +
                   lua_vector(o.position) + ")";
          },
          [&](const DeletePathPoint& o) {
            return "m:delete_point(" + quoted(o.muscle) + ", " + index(o.index) + ")";
          },
          [&](const SetPointSegment& o) {
            return "m:set_point_segment(" + quoted(o.muscle) + ", " + index(o.index) + ", " +
                   quoted(o.segment) + ")";
          },
          [&](const SetPointRange& o) {
            const int c = model.find_coordinate(o.coordinate);
            const bool degrees = c >= 0 && is_rotational(model, c);
            auto number = [&](double v) { return degrees ? lua_degrees(v) : lua_number(v); };
            return "m:set_point_range(" + quoted(o.muscle) + ", " + index(o.index) + ", " +
                   quoted(o.coordinate) + ", " + number(o.min) + ", " + number(o.max) + ")";
          },
          [&](const ClearPointRange& o) {
            std::string line = "m:clear_point_range(" + quoted(o.muscle) + ", " + index(o.index);
            if (!o.coordinate.empty()) line += ", " + quoted(o.coordinate);
            return line + ")";
          },
          [&](const TendonTransfer& o) {
            std::string line = "m:transfer(" + quoted(o.muscle) + ", {segment = " +
                               quoted(o.segment);
            if (o.points.empty()) {
              line += ", point = " + (o.positions.empty() ? std::string("{}")
                                                          : lua_vector(o.positions.front()));
            } else {
              line += ", points = {";
              for (std::size_t i = 0; i < o.points.size(); ++i) {
                line += (i ? ", " : "") + index(o.points[i]);
              }
              line += "}, positions = {";
              for (std::size_t i = 0; i < o.positions.size(); ++i) {
                line += (i ? ", " : "") + lua_vector(o.positions[i]);
              }
              line += "}";
            }
            return line + "})";
          },
          [&](const RestoreMuscle& o) { return "m:restore_muscle(" + quoted(o.muscle) + ")"; },
          [&](const MoveFunctionPoint& o) {
            return "m:move_function_point(" + quoted(o.function) + ", " + index(o.index) + ", " +
                   lua_number(o.x) + ", " + lua_number(o.y) + ")";
          },
          [&](const AddFunctionPoint& o) {
            return "m:add_function_point(" + quoted(o.function) + ", " + lua_number(o.x) + ", " +
                   lua_number(o.y) + ")";
          },
          [&](const DeleteFunctionPoint& o) {
            return "m:delete_function_point(" + quoted(o.function) + ", " + index(o.index) + ")";
          },
          [&](const SetJointConstant& o) {
            const std::string value =
                Joint::is_rotation(o.dof) ? lua_degrees(o.value) : lua_number(o.value);
            return "m:set_joint_constant(" + quoted(o.joint) + ", " + quoted(dof_name(o.dof)) +
                   ", " + index(o.term) + ", " + value + ")";
          },
          [&](const SetJointAxis& o) {
            return "m:set_joint_axis(" + quoted(o.joint) + ", " + quoted(dof_name(kR1 + o.axis)) +
                   ", " + lua_vector(o.direction) + ")";
          },
          [&](const SetCoordinate& o) {
            const int c = model.find_coordinate(o.coordinate);
            const bool degrees = c >= 0 && is_rotational(model, c);
            return "m:set_coordinate(" + quoted(o.coordinate) + ", " +
                   (degrees ? lua_degrees(o.value) : lua_number(o.value)) + ")";
          },
          [&](const RemoveMuscle& o) { return "m:remove_muscle(" + quoted(o.muscle) + ")"; },
          [&](const RestoreJoint& o) { return "m:restore_joint(" + quoted(o.joint) + ")"; },
          [&](const Osteotomy& o) {
            const bool distal = o.moving == Osteotomy::Moving::Distal;
            std::string line =
                "m:osteotomy{segment = " + quoted(o.segment) + ", point = " + lua_vector(o.point) +
                ", normal = " + lua_vector(o.normal) +
                ", moving = " + (distal ? "\"distal\"" : "\"proximal\"") +
                ", translate = " + lua_vector(o.translation) +
                ", rotate = {axis = " + lua_vector(o.axis) + ", angle = " + lua_degrees(o.angle) +
                ", pivot = " + lua_vector(o.pivot) + "}";
            if (!o.new_segment.empty()) line += ", name = " + quoted(o.new_segment);
            if (!o.new_joint.empty()) line += ", joint = " + quoted(o.new_joint);
            if (!o.cut_bones) line += ", bones = false";
            if (o.keep_fiber_lengths) line += ", keep_fiber_lengths = true";
            return line + "}";
          },
      },
      op);
}

}  // namespace reconsim
