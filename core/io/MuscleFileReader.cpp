#include "reconsim/io/MuscleFileReader.h"

#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "reconsim/io/NumberFormat.h"
#include "reconsim/io/TokenStream.h"
#include "reconsim/model/Units.h"

namespace reconsim {

namespace {

struct CurveBlock {
  const char* begin;
  const char* end;
  MuscleCurve curve;
};

// The inline curve blocks. The 1990 file names the active and passive
// force-length curves "...forcevelocitycurve" (Appendix A); those spellings mean
// the force-length curves, as SIMM read them.
const CurveBlock kCurveBlocks[] = {
    {"begintendonforcelengthcurve", "endtendonforcelengthcurve", MuscleCurve::TendonForceLength},
    {"beginactiveforcelengthcurve", "endactiveforcelengthcurve", MuscleCurve::ActiveForceLength},
    {"begininactiveforcevelocitycurve", "endinactiveforcevelocitycurve",
     MuscleCurve::ActiveForceLength},
    {"beginpassiveforcelengthcurve", "endpassiveforcelengthcurve", MuscleCurve::PassiveForceLength},
    {"beginpassiveforcevelocitycurve", "endpassiveforcevelocitycurve",
     MuscleCurve::PassiveForceLength},
    {"beginforcevelocitycurve", "endforcevelocitycurve", MuscleCurve::ForceVelocity},
};

struct ParameterKeyword {
  const char* keyword;
  MuscleParameter parameter;
};

// `force_max`, `penetration_angle` and `penmatn_angle` are how Appendix A spells
// max_force and pennation_angle.
const ParameterKeyword kParameterKeywords[] = {
    {"max_force", MuscleParameter::MaxForce},
    {"force_max", MuscleParameter::MaxForce},
    {"optimal_fiber_length", MuscleParameter::OptimalFiberLength},
    {"tendon_slack_length", MuscleParameter::TendonSlackLength},
    {"pennation_angle", MuscleParameter::PennationAngle},
    {"penetration_angle", MuscleParameter::PennationAngle},
    {"penmatn_angle", MuscleParameter::PennationAngle},
    {"activation", MuscleParameter::Activation},
    {"max_contraction_velocity", MuscleParameter::MaxContractionVelocity},
};

// Numbers the 1990 default muscle carries that the isometric model does not use.
const char* const kKeptUnusedParameters[] = {"tendon_stress@max_force", "tendon_elastic_modulus"};

class MuscleFileParser {
 public:
  MuscleFileParser(std::vector<Token> tokens, const std::string& file_name, Dialect dialect,
                   const Model& model)
      : ts_(std::move(tokens), file_name), dialect_(dialect), model_(model) {}

  // Parses into copies, so that an error leaves the caller's model untouched.
  void parse(std::optional<Muscle>& default_muscle, std::vector<Muscle>& muscles) {
    muscles.reserve(ts_.count("beginmuscle"));
    while (!ts_.at_end()) {
      const Token& keyword = ts_.next("a keyword");
      if (keyword.text == "beginmuscle") {
        parse_muscle(keyword, default_muscle, muscles);
      } else if (keyword.text.rfind("end", 0) == 0) {
        ts_.fail(keyword.where, "'" + keyword.text + "' without a matching begin");
      } else if (keyword.text.rfind("begin", 0) == 0) {
        ts_.fail(keyword.where, "unsupported block '" + keyword.text + "' in a muscle file");
      } else {
        ts_.fail(keyword.where, "unknown keyword '" + keyword.text + "' in a muscle file");
      }
    }
  }

 private:
  void parse_muscle(const Token& keyword, std::optional<Muscle>& default_muscle,
                    std::vector<Muscle>& muscles) {
    if (!ts_.same_line(keyword)) ts_.fail(keyword.where, "'beginmuscle' needs a muscle name");
    const Token& name = ts_.next("a muscle name");
    if (name.text.rfind("begin", 0) == 0 || name.text.rfind("end", 0) == 0 || name.text == "(") {
      ts_.fail(name.where, "'beginmuscle' needs a muscle name, found '" + name.text + "'");
    }
    const bool is_default = name.text == "defaultmuscle";
    if (is_default && (default_muscle || !muscles.empty())) {
      ts_.fail(name.where, default_muscle ? "a second defaultmuscle"
                                          : "the defaultmuscle must come before every muscle");
    }
    auto [it, inserted] = muscle_names_.emplace(name.text, name.where);
    if (!inserted) {
      ts_.fail(name.where, "duplicate muscle '" + name.text + "' (first defined at " +
                               it->second.to_string() + ")");
    }
    Muscle muscle;
    muscle.name = name.text;
    std::map<std::string, SourceLocation> seen;  // what this block has set already
    for (;;) {
      const Token& t = ts_.next("'endmuscle'");
      if (t.text == "endmuscle") break;
      if (t.text == "beginpoints") {
        once(seen, t, "the path");
        parse_points(muscle);
      } else if (t.text == "begingroups" || t.text == "beginngroups") {
        once(seen, t, "the groups");
        parse_groups(muscle);
      } else if (const CurveBlock* block = find_curve_block(t.text)) {
        once(seen, t, to_string(block->curve));
        muscle.curve(block->curve) = parse_curve(t, *block, muscle.name);
      } else if (const ParameterKeyword* p = find_parameter(t.text)) {
        once(seen, t, to_string(p->parameter));
        muscle.parameter(p->parameter) = parse_parameter(p->parameter, muscle.name);
      } else if (is_kept_unused(t.text)) {
        once(seen, t, t.text.c_str());
        muscle.extra_parameters.emplace_back(t.text, ts_.next_number(t.text.c_str()));
      } else if (t.text == "wrapobject") {
        if (is_default) {
          ts_.fail(t.where,
                   "the defaultmuscle cannot wrap: other muscles do not inherit wraps; "
                   "give each muscle its own 'wrapobject' lines");
        }
        parse_wrap(t, muscle);
      } else if (t.text == "wrapobjects") {
        ts_.fail(t.where,
                 "SIMM renamed 'wrapobjects' to 'wrapobject': one line per wrap, "
                 "'wrapobject NAME [hybrid|midpoint|axial] [range START END]'");
      } else if (t.text == "beginmuscle") {
        ts_.fail(t.where,
                 "'beginmuscle' inside muscle " + muscle.name + ": 'endmuscle' is missing");
      } else if (t.text.rfind("begin", 0) == 0 || t.text.rfind("end", 0) == 0) {
        ts_.fail(t.where, "'" + t.text + "' inside muscle " + muscle.name +
                              (t.text.rfind("begin", 0) == 0 ? ": unsupported block"
                                                             : ": 'endmuscle' is missing"));
      } else {
        ts_.fail(t.where, "unknown keyword '" + t.text + "' in muscle " + muscle.name);
      }
    }
    check_wrap_ranges(muscle);
    if (!is_default && muscle.points.size() < 2) {
      ts_.fail(name.where, "muscle " + muscle.name + " has " +
                               std::to_string(muscle.points.size()) +
                               (muscle.points.size() == 1 ? " path point" : " path points") +
                               "; at least 2 (origin and insertion) are needed");
    }
    if (is_default) {
      default_muscle = std::move(muscle);
    } else {
      muscles.push_back(std::move(muscle));
    }
  }

  void once(std::map<std::string, SourceLocation>& seen, const Token& t, const std::string& what) {
    auto [it, inserted] = seen.emplace(what, t.where);
    if (!inserted) {
      ts_.fail(t.where,
               what + " is given twice in one muscle (first at " + it->second.to_string() + ")");
    }
  }

  static const CurveBlock* find_curve_block(const std::string& t) {
    for (const CurveBlock& b : kCurveBlocks) {
      if (t == b.begin) return &b;
    }
    return nullptr;
  }
  static const ParameterKeyword* find_parameter(const std::string& t) {
    for (const ParameterKeyword& p : kParameterKeywords) {
      if (t == p.keyword) return &p;
    }
    return nullptr;
  }
  static bool is_kept_unused(const std::string& t) {
    for (const char* k : kKeptUnusedParameters) {
      if (t == k) return true;
    }
    return false;
  }

  double parse_parameter(MuscleParameter p, const std::string& muscle) {
    const Token& t = ts_.peek(to_string(p));
    const double value = ts_.next_number(to_string(p));
    auto out_of_range = [&](const char* rule) {
      ts_.fail(t.where, std::string(to_string(p)) + " of " + muscle + " must be " + rule +
                            "; found " + t.text);
    };
    switch (p) {
      case MuscleParameter::MaxForce:
        if (value < 0) out_of_range("zero or more");
        return value;
      case MuscleParameter::OptimalFiberLength:
      case MuscleParameter::TendonSlackLength:
      case MuscleParameter::MaxContractionVelocity:
        if (!(value > 0)) out_of_range("greater than zero");
        return value;
      case MuscleParameter::PennationAngle:  // degrees in both dialects
        if (value < 0 || value >= 90) out_of_range("at least 0 and below 90 degrees");
        return degrees_to_radians(value);
      case MuscleParameter::Activation:
        if (value < 0 || value > 1) out_of_range("between 0 and 1");
        return value;
    }
    return value;
  }

  ScalarFunction parse_curve(const Token& keyword, const CurveBlock& block,
                             const std::string& muscle) {
    std::vector<double> x, y;
    std::vector<SourceLocation> where;
    const std::string expected_end = std::string("'") + block.end + "'";
    while (!ts_.accept(block.end)) {
      const Token& t = ts_.peek(expected_end.c_str());
      if (t.text != "(") {
        ts_.fail(t.where, std::string("expected a point '(x, y)' or '") + block.end +
                              "' in muscle " + muscle + ", found '" + t.text + "'");
      }
      where.push_back(t.where);
      const auto [a, b] = ts_.next_pair("a curve point");
      x.push_back(a);
      y.push_back(b);
    }
    if (auto problem = ScalarFunction::find_problem(x, y)) {
      const SourceLocation at =
          problem->first < where.size() ? where[problem->first] : keyword.where;
      ts_.fail(
          at, std::string(to_string(block.curve)) + " curve of " + muscle + ": " + problem->second);
    }
    return ScalarFunction(FunctionKind::NaturalCubicSpline, std::move(x), std::move(y));
  }

  // `wrapobject NAME [hybrid|midpoint|axial] [range START END]`, all on one line. The
  // method defaults to the object's `wrapmethod`; START and END are 1-based path points,
  // a value below 1 meaning the first or the last.
  void parse_wrap(const Token& keyword, Muscle& muscle) {
    const std::string what = "muscle " + muscle.name;
    if (!ts_.same_line(keyword)) {
      ts_.fail(keyword.where, "'wrapobject' needs the name of a wrap object of the joint file");
    }
    const Token& name = ts_.next("a wrap object name");
    MuscleWrap wrap;
    wrap.object = model_.find_wrap_object(name.text);
    if (wrap.object < 0) {
      std::string known;
      for (const WrapObject& o : model_.wrap_objects) known += (known.empty() ? "" : ", ") + o.name;
      ts_.fail(
          name.where,
          what + " wraps over '" + name.text + "', which the joint file does not define" +
              (known.empty() ? " (it defines no wrap objects)" : " (it defines " + known + ")"));
    }
    wrap.method = model_.wrap_objects[wrap.object].method;
    if (ts_.same_line(keyword) && !ts_.next_is("range")) {
      const Token& method = ts_.next("a wrap method");
      if (!parse_wrap_method(method.text, wrap.method)) {
        ts_.fail(method.where, what + ": expected hybrid, midpoint, axial or 'range' after '" +
                                   name.text + "', found '" + method.text + "'");
      }
    }
    if (ts_.same_line(keyword)) {
      const Token& range = ts_.next("'range'");
      if (range.text != "range") {
        ts_.fail(range.where, what + ": expected 'range START END' after the wrap method, found '" +
                                  range.text + "'");
      }
      int* ends[] = {&wrap.first, &wrap.last};
      for (int* end : ends) {
        if (!ts_.same_line(keyword)) {
          ts_.fail(range.where, what + ": 'range' needs two path point numbers, START END");
        }
        const Token& value = ts_.next("a path point number");
        int n = 0;
        const char* last = value.text.data() + value.text.size();
        const auto result = std::from_chars(value.text.data(), last, n);
        if (result.ec != std::errc() || result.ptr != last || n == 0) {
          ts_.fail(value.where, what +
                                    ": a wrap range's ends are path point numbers from 1 "
                                    "(or -1 for the first or last point), found '" +
                                    value.text + "'");
        }
        *end = n < 1 ? -1 : n;
      }
      if (ts_.same_line(keyword)) {
        const Token& extra = ts_.peek("");
        ts_.fail(extra.where, what + ": unexpected '" + extra.text + "' after the wrap range");
      }
    }
    wrap_where_.push_back(keyword.where);
    muscle.wraps.push_back(wrap);
  }

  // Once the muscle's points are known: each range lies within them, start before end.
  void check_wrap_ranges(const Muscle& muscle) {
    const int count = static_cast<int>(muscle.points.size());
    const std::size_t first = wrap_where_.size() - muscle.wraps.size();
    for (std::size_t i = 0; i < muscle.wraps.size(); ++i) {
      const MuscleWrap& w = muscle.wraps[i];
      const SourceLocation& at = wrap_where_[first + i];
      for (int end : {w.first, w.last}) {
        if (end > count) {
          ts_.fail(at, "muscle " + muscle.name + ": its wrap range names point " +
                           std::to_string(end) + " but the muscle has " + std::to_string(count) +
                           " points");
        }
      }
      if (w.first > 0 && w.last > 0 && w.first >= w.last) {
        ts_.fail(at, "muscle " + muscle.name +
                         ": a wrap range runs from a point to a later one; "
                         "found range " +
                         std::to_string(w.first) + " " + std::to_string(w.last));
      }
    }
  }

  void parse_groups(Muscle& muscle) {
    for (;;) {
      const Token& t = ts_.next("'endgroups'");
      if (t.text == "endgroups") return;
      // A muscle's keyword is no group name: the list ran on past a missing endgroups.
      if (t.text.rfind("begin", 0) == 0 || t.text == "endmuscle" || t.text == "endpoints" ||
          t.text == "(" || t.text == ")" || t.text == "," || t.text == "wrapobject" ||
          find_parameter(t.text) || is_kept_unused(t.text)) {
        ts_.fail(t.where,
                 "'endgroups' is missing in muscle " + muscle.name + " (found '" + t.text + "')");
      }
      muscle.groups.push_back(t.text);
    }
  }

  // `x y z segment SEG [range q (lo, hi)]...` or, in the 1990 dialect,
  // `x y z segment SEG ranges N q (lo, hi) ...`.
  void parse_points(Muscle& muscle) {
    while (!ts_.accept("endpoints")) {
      const Token& first = ts_.peek("'endpoints'");
      double probe;
      if (!TokenStream::parse_number(first.text, probe) && !is_function_call(first)) {
        ts_.fail(first.where,
                 "expected a path point 'x y z segment NAME' or 'endpoints' in "
                 "muscle " +
                     muscle.name + ", found '" + first.text + "'");
      }
      PathPoint point;
      for (int i = 0; i < 3; ++i) {
        if (is_function_call(ts_.peek("a point coordinate"))) {
          point.moving[i] = parse_point_motion(muscle);
        } else {
          point.position[i] = ts_.next_number("a point coordinate");
        }
      }
      const Token keyword = ts_.peek("'segment'");
      ts_.expect("segment");
      if (!ts_.same_line(keyword)) ts_.fail(keyword.where, "'segment' needs a segment name");
      const Token& segment = ts_.next("a segment name");
      point.segment = model_.find_segment(segment.text);
      if (point.segment < 0) ts_.fail(segment.where, "unknown segment '" + segment.text + "'");
      for (;;) {
        if (ts_.accept("range")) {
          point.ranges.push_back(parse_range());
        } else if (ts_.next_is("ranges")) {
          const Token& ranges = ts_.next("");
          const int count = ts_.next_count("the number of ranges", 8);
          for (int i = 0; i < count; ++i) {
            // The next point (a number on another line) or endpoints where a coordinate
            // name should be: too few ranges.
            double number;
            if (ts_.next_is("endpoints") ||
                (!ts_.at_end() && !ts_.same_line(ranges) &&
                 TokenStream::parse_number(ts_.peek("").text, number))) {
              ts_.fail(ranges.where, "'ranges " + std::to_string(count) + "' declares " +
                                         std::to_string(count) + " ranges but gives " +
                                         std::to_string(i));
            }
            point.ranges.push_back(parse_range());
          }
        } else {
          break;
        }
      }
      muscle.points.push_back(std::move(point));
    }
  }

  // `fN(` where a number should be: a coordinate of a moving point.
  bool is_function_call(const Token& t) {
    double number;
    return !TokenStream::parse_number(t.text, number) && model_.find_function(t.text) >= 0;
  }

  // `fN(GC)`: the point's coordinate follows function fN of the joint file at GC.
  PointMotion parse_point_motion(const Muscle& muscle) {
    const Token& function = ts_.next("a function name");
    ts_.expect("(");
    const Token& coordinate = ts_.next("a coordinate name");
    ts_.expect(")");
    PointMotion motion{model_.find_function(function.text),
                       model_.find_coordinate(coordinate.text)};
    if (motion.coordinate < 0) {
      ts_.fail(coordinate.where, "undefined coordinate '" + coordinate.text +
                                     "' in a moving point of muscle " + muscle.name);
    }
    moving_uses_.push_back({motion, function.where});
    return motion;
  }

 public:
  struct MovingUse {
    PointMotion motion;
    SourceLocation where;
  };
  // Every `fN(GC)` read, for the units of the functions (parse_muscle_tokens).
  std::vector<MovingUse> moving_uses_;

 private:
  CoordinateRange parse_range() {
    const Token& coordinate = ts_.next("a coordinate name");
    CoordinateRange range;
    range.coordinate = model_.find_coordinate(coordinate.text);
    if (range.coordinate < 0) {
      ts_.fail(coordinate.where, "undefined coordinate '" + coordinate.text + "'");
    }
    const Token& open = ts_.peek("a range '(lo, hi)'");
    auto [lo, hi] = ts_.next_pair("a range '(lo, hi)'");
    if (lo > hi) std::swap(lo, hi);
    // 1990: radians. Later dialect: degrees for a rotational coordinate.
    const bool rotational = model_.coordinates[range.coordinate].kind == CoordinateKind::Rotational;
    const double per_si = dialect_ == Dialect::Simm && rotational ? radians_to_degrees(1.0) : 1.0;
    range.min = from_file_units(lo, per_si);
    range.max = from_file_units(hi, per_si);
    (void)open;
    return range;
  }

  TokenStream ts_;
  Dialect dialect_;
  const Model& model_;
  std::map<std::string, SourceLocation> muscle_names_;
  std::vector<SourceLocation> wrap_where_;  // of each wrapobject line read
};

}  // namespace

// The later dialect writes a function's x in degrees when its coordinate is
// rotational; its y, for a moving point, is a length (metres). The joint file's
// reader converted the functions its joints use; one that only moving points use
// is converted here, once. A function a joint uses for a rotation (y in degrees)
// cannot also be a point's coordinate.
void convert_moving_point_functions(Model& model, Dialect dialect,
                                    const std::vector<MuscleFileParser::MovingUse>& uses) {
  std::set<int> used_by_joints;
  std::map<int, bool> rotation_dof;  // function -> used for a rotation
  for (const Joint& joint : model.joints) {
    for (int dof = 0; dof < kDofCount; ++dof) {
      for (const DofTerm& term : joint.dofs[dof].terms) {
        if (term.kind != DofTerm::Kind::Function) continue;
        used_by_joints.insert(term.function);
        rotation_dof[term.function] = rotation_dof[term.function] || Joint::is_rotation(dof);
      }
    }
  }
  std::map<int, CoordinateKind> converted;
  for (const auto& use : uses) {
    const int f = use.motion.function;
    const CoordinateKind kind = model.coordinates[use.motion.coordinate].kind;
    if (rotation_dof[f]) {
      throw ParseError(use.where, "function " + model.functions[f].name +
                                      " turns a joint (an angle), so it cannot also give a "
                                      "moving point's coordinate (a length)");
    }
    if (const auto done = converted.find(f); done != converted.end()) {
      if (done->second != kind) {
        throw ParseError(use.where,
                         "function " + model.functions[f].name +
                             " is used with a rotational and a translational coordinate");
      }
      continue;
    }
    converted[f] = kind;
    if (used_by_joints.count(f) || dialect != Dialect::Simm || kind != CoordinateKind::Rotational) {
      continue;
    }
    const ScalarFunction& old = model.functions[f].curve;
    std::vector<double> x = old.x();
    for (double& v : x) v = degrees_to_radians(v);
    model.functions[f].curve = ScalarFunction(old.kind(), x, old.y());
  }
}

void parse_muscle_tokens(std::vector<Token> tokens, const std::string& file_name, Dialect dialect,
                         Model& model) {
  std::optional<Muscle> default_muscle;
  std::vector<Muscle> muscles;
  MuscleFileParser parser(std::move(tokens), file_name, dialect, model);
  parser.parse(default_muscle, muscles);
  convert_moving_point_functions(model, dialect, parser.moving_uses_);
  model.default_muscle = std::move(default_muscle);
  model.muscles = std::move(muscles);
  model.rebuild_groups();
}

void read_muscle_file(const std::string& path, Dialect dialect, Model& model,
                      const ReadOptions& options) {
  PreprocessorOptions pre;
  pre.include_paths = options.include_paths;
  Preprocessor preprocessor(pre);
  std::vector<Token> tokens = preprocessor.tokenize_file(path);
  if (tokens.empty()) throw ParseError({path, 0, 0}, "the muscle file defines no muscles");
  parse_muscle_tokens(std::move(tokens), path, dialect, model);
}

}  // namespace reconsim
