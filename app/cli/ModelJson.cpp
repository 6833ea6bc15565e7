#include "cli/ModelJson.h"

#include <iomanip>
#include <sstream>

#include "cli/ModelArguments.h"
#include "reconsim/io/JointFileReader.h"
#include "reconsim/model/Units.h"
#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {

namespace {

using Json = nlohmann::ordered_json;

Json dof_json(const Model& model, int dof, const Dof& value) {
  Json terms = Json::array();
  for (const DofTerm& term : value.terms) {
    if (term.kind == DofTerm::Kind::Constant) {
      terms.push_back({{"constant", Joint::is_rotation(dof) ? radians_to_degrees(term.constant)
                                                            : term.constant}});
    } else {
      terms.push_back({{"function", model.functions[term.function].name},
                       {"coordinate", model.coordinates[term.coordinate].name}});
    }
  }
  return terms;
}

Json muscle_parameters(const Model& model, int m) {
  const Muscle& muscle = model.muscles[m];
  Json json;
  auto put = [&](const char* key, MuscleParameter p, double scale) {
    json[key] = model.parameter(m, p) * scale;
    if (!muscle.parameter(p)) json["inherited"].push_back(to_string(p));
  };
  put("max_force", MuscleParameter::MaxForce, 1.0);
  put("optimal_fiber_length", MuscleParameter::OptimalFiberLength, 1.0);
  put("tendon_slack_length", MuscleParameter::TendonSlackLength, 1.0);
  put("pennation_angle_deg", MuscleParameter::PennationAngle, radians_to_degrees(1.0));
  put("activation", MuscleParameter::Activation, 1.0);
  put("max_contraction_velocity", MuscleParameter::MaxContractionVelocity, 1.0);
  return json;
}

// A wrap object as `info --json` gives it: lengths in metres, angles in degrees.
Json wrap_object_json(const Model& model, const WrapObject& w) {
  Json json{{"name", w.name},
            {"shape", to_string(w.shape)},
            {"segment", model.segments[w.segment].name},
            {"translation", {w.translation.x(), w.translation.y(), w.translation.z()}},
            {"xyz_body_rotation_deg",
             {radians_to_degrees(w.xyz_body_rotation.x()), radians_to_degrees(w.xyz_body_rotation.y()),
              radians_to_degrees(w.xyz_body_rotation.z())}},
            {"quadrant", to_string(w.quadrant)},
            {"active", w.active}};
  switch (w.shape) {
    case WrapShape::Sphere: json["radius"] = w.radius; break;
    case WrapShape::Cylinder: json["radius"] = w.radius, json["length"] = w.length; break;
    case WrapShape::Ellipsoid:
      json["dimensions"] = {w.dimensions.x(), w.dimensions.y(), w.dimensions.z()};
      break;
    case WrapShape::Torus:
      json["inner_radius"] = w.inner_radius, json["outer_radius"] = w.outer_radius;
      break;
  }
  return json;
}

}  // namespace

Json model_to_json(const LoadedModel& loaded) {
  const Model& model = loaded.model;
  Json json;
  json["name"] = model.name;
  json["dialect"] = to_string(loaded.dialect);
  json["joint_file"] = loaded.joint_file;
  json["muscle_file"] = loaded.muscle_file;
  json["units"] = {{"length", "m"}, {"force", "N"}, {"angle", "deg"}};

  json["segments"] = Json::array();
  for (const Segment& s : model.segments) {
    json["segments"].push_back({{"name", s.name}, {"bone_files", s.bone_files}});
  }
  json["coordinates"] = Json::array();
  for (const Coordinate& c : model.coordinates) {
    json["coordinates"].push_back(
        {{"name", c.name},
         {"kind", c.kind == CoordinateKind::Rotational ? "rotational" : "translational"},
         {"unit", coordinate_unit(c)},
         {"range", {coordinate_to_user(c, c.range_min), coordinate_to_user(c, c.range_max)}},
         {"default_value", coordinate_to_user(c, c.default_value)},
         {"clamped", c.clamped},
         {"locked", c.locked}});
  }
  json["joints"] = Json::array();
  for (const Joint& j : model.joints) {
    Json joint{{"name", j.name},
               {"parent", model.segments[j.parent].name},
               {"child", model.segments[j.child].name}};
    for (JointStep s : j.order) joint["order"].push_back(to_string(s));
    for (const auto& axis : j.axes) joint["axes"].push_back({axis.x(), axis.y(), axis.z()});
    for (int dof = 0; dof < kDofCount; ++dof)
      joint["dofs"][dof_name(dof)] = dof_json(model, dof, j.dofs[dof]);
    json["joints"].push_back(joint);
  }
  json["functions"] = Json::array();
  const std::vector<FunctionUnits> units = later_dialect_function_units(model);
  for (std::size_t f = 0; f < model.functions.size(); ++f) {
    const KinematicFunction& function = model.functions[f];
    Json points = Json::array();
    for (std::size_t k = 0; k < function.curve.size(); ++k) {
      points.push_back(
          {function.curve.x()[k] * units[f].x_scale, function.curve.y()[k] * units[f].y_scale});
    }
    json["functions"].push_back(
        {{"name", function.name}, {"kind", to_string(function.curve.kind())}, {"points", points}});
  }
  json["muscles"] = Json::array();
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    const Muscle& muscle = model.muscles[m];
    Json points = Json::array();
    for (const PathPoint& p : muscle.points) {
      Json point{{"segment", model.segments[p.segment].name},
                 {"position", {p.position.x(), p.position.y(), p.position.z()}}};
      for (const CoordinateRange& r : p.ranges) {
        const Coordinate& c = model.coordinates[r.coordinate];
        point["ranges"].push_back(
            {{"coordinate", c.name},
             {"range", {coordinate_to_user(c, r.min), coordinate_to_user(c, r.max)}}});
      }
      points.push_back(point);
    }
    Json entry{{"name", muscle.name}, {"groups", muscle.groups}};
    const Json parameters = muscle_parameters(model, m);
    for (const auto& item : parameters.items()) entry[item.key()] = item.value();
    entry["points"] = points;
    if (muscle.model) entry["model"] = muscle.model->kind();
    entry["wraps"] = Json::array();
    for (const MuscleWrap& w : muscle.wraps) {
      entry["wraps"].push_back({{"object", model.wrap_objects[w.object].name},
                                {"method", to_string(w.method)},
                                {"range", {w.first, w.last}}});
    }
    json["muscles"].push_back(entry);
  }
  json["wrap_objects"] = Json::array();
  for (const WrapObject& w : model.wrap_objects) json["wrap_objects"].push_back(wrap_object_json(model, w));
  json["groups"] = Json::array();
  for (const MuscleGroup& g : model.groups) {
    Json members = Json::array();
    for (int m : g.muscles) members.push_back(model.muscles[m].name);
    json["groups"].push_back({{"name", g.name}, {"muscles", members}});
  }
  json["warnings"] = loaded.warnings;
  return json;
}

namespace {

// A wrap object's sizes as its shape has them, metres.
std::string wrap_sizes(const WrapObject& w) {
  std::ostringstream out;
  switch (w.shape) {
    case WrapShape::Sphere: out << "radius " << w.radius; break;
    case WrapShape::Cylinder: out << "radius " << w.radius << ", length " << w.length; break;
    case WrapShape::Ellipsoid:
      out << "dimensions " << w.dimensions.x() << " " << w.dimensions.y() << " "
          << w.dimensions.z();
      break;
    case WrapShape::Torus:
      out << "inner radius " << w.inner_radius << ", outer radius " << w.outer_radius;
      break;
  }
  return out.str();
}

}  // namespace

void print_model_summary(const LoadedModel& loaded, std::ostream& out) {
  const Model& model = loaded.model;
  out << "Model: " << (model.name.empty() ? "(unnamed)" : model.name) << "\n"
      << "Files: " << loaded.joint_file
      << (loaded.muscle_file.empty() ? "" : ", " + loaded.muscle_file) << " (dialect "
      << to_string(loaded.dialect) << ")\n";
  out << "\nSegments (" << model.segments.size() << "):\n";
  for (const Segment& s : model.segments) {
    out << "  " << s.name;
    for (const std::string& b : s.bone_files) out << "  " << b;
    out << "\n";
  }
  out << "\nCoordinates (" << model.coordinates.size() << "):\n";
  for (const Coordinate& c : model.coordinates) {
    out << "  " << std::left << std::setw(16) << c.name << " ["
        << coordinate_to_user(c, c.range_min) << ", " << coordinate_to_user(c, c.range_max) << "] "
        << coordinate_unit(c) << ", default " << coordinate_to_user(c, c.default_value)
        << (c.clamped ? ", clamped" : "") << "\n";
  }
  out << "\nJoints (" << model.joints.size() << "):\n";
  for (const Joint& j : model.joints) {
    out << "  " << std::setw(10) << j.name << " " << model.segments[j.parent].name << " -> "
        << model.segments[j.child].name << ", order";
    for (JointStep s : j.order) out << " " << to_string(s);
    out << "\n";
  }
  out << "\nFunctions (" << model.functions.size() << "):";
  for (const KinematicFunction& f : model.functions) out << " " << f.name;
  out << "\n\nMuscles (" << model.muscles.size() << "):\n";
  out << "  " << std::setw(10) << "name" << std::right << std::setw(10) << "F0M (N)"
      << std::setw(10) << "l0M (m)" << std::setw(10) << "lsT (m)" << std::setw(10) << "alpha(deg)"
      << "  groups\n";
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    out << "  " << std::left << std::setw(10) << model.muscles[m].name << std::right
        << std::setw(10) << model.parameter(m, MuscleParameter::MaxForce) << std::setw(10)
        << model.parameter(m, MuscleParameter::OptimalFiberLength) << std::setw(10)
        << model.parameter(m, MuscleParameter::TendonSlackLength) << std::setw(10)
        << radians_to_degrees(model.parameter(m, MuscleParameter::PennationAngle)) << " ";
    for (const std::string& g : model.muscles[m].groups) out << " " << g;
    out << "\n";
  }
  out << "\nWrap objects (" << model.wrap_objects.size() << "):\n";
  for (const WrapObject& w : model.wrap_objects) {
    out << "  " << std::left << std::setw(16) << w.name << std::right << " " << to_string(w.shape)
        << " on " << model.segments[w.segment].name << ", " << wrap_sizes(w) << " m, quadrant "
        << to_string(w.quadrant) << (w.active ? "" : ", inactive") << "; wrapped by";
    int users = 0;
    for (const Muscle& muscle : model.muscles) {
      for (const MuscleWrap& mw : muscle.wraps) {
        if (&model.wrap_objects[mw.object] == &w) {
          out << " " << muscle.name;
          ++users;
        }
      }
    }
    out << (users ? "\n" : " none\n");
  }
  out << "\nGroups (" << model.groups.size() << "):\n";
  for (const MuscleGroup& g : model.groups) {
    out << "  " << std::left << std::setw(12) << g.name << std::right;
    for (int m : g.muscles) out << " " << model.muscles[m].name;
    out << "\n";
  }
}

}  // namespace reconsim
