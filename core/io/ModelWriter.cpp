#include "reconsim/io/ModelWriter.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "reconsim/io/BoneFile.h"
#include "reconsim/io/JointFileReader.h"
#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Units.h"
#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {

namespace {

const char* function_block(FunctionKind kind) {
  switch (kind) {
    case FunctionKind::NaturalCubicSpline:
      return "naturalcubicspline";
    case FunctionKind::Linear:
      return "linearfunction";
    case FunctionKind::Step:
      return "stepfunction";
  }
  return "naturalcubicspline";
}

std::string vector_text(const Eigen::Vector3d& v) {
  return format_number(v.x()) + " " + format_number(v.y()) + " " + format_number(v.z());
}

void write_points(std::ostream& out, const ScalarFunction& f, double x_scale, double y_scale) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    out << "(" << format_scaled(f.x()[i], x_scale) << ", " << format_scaled(f.y()[i], y_scale)
        << ")\n";
  }
}

double coordinate_scale(const Coordinate& c) {
  return c.kind == CoordinateKind::Rotational ? radians_to_degrees(1.0) : 1.0;
}

void write_dof(std::ostream& out, const Model& model, int dof, const Dof& value) {
  out << dof_name(dof);
  for (const DofTerm& term : value.terms) {
    if (term.kind == DofTerm::Kind::Constant) {
      out << " constant "
          << format_scaled(term.constant, Joint::is_rotation(dof) ? radians_to_degrees(1.0) : 1.0);
    } else {
      out << " function " << model.functions[term.function].name << "("
          << model.coordinates[term.coordinate].name << ")";
    }
  }
  out << "\n";
}

// SIMM's wrap object block (docs/formats.md); rotations in degrees.
void write_wrap_object(std::ostream& out, const Model& model, const WrapObject& wrap) {
  out << "\nbeginwrapobject " << wrap.name << "\n";
  out << "wraptype " << to_string(wrap.shape) << "\n";
  out << "segment " << model.segments[wrap.segment].name << "\n";
  switch (wrap.shape) {
    case WrapShape::Sphere:
      out << "radius " << format_number(wrap.radius) << "\n";
      break;
    case WrapShape::Cylinder:
      out << "radius " << format_number(wrap.radius) << "\n";
      out << "height " << format_number(wrap.length) << "\n";
      break;
    case WrapShape::Ellipsoid:
      out << "radius " << vector_text(wrap.dimensions) << "\n";
      break;
    case WrapShape::Torus:
      out << "radius " << format_number(wrap.inner_radius) << " "
          << format_number(wrap.outer_radius) << "\n";
      break;
  }
  // SIMM spells the unconstrained quadrant "none" (it knows no "all").
  out << "quadrant " << (wrap.quadrant.constrained() ? to_string(wrap.quadrant) : "none") << "\n";
  out << "wrapmethod " << to_string(wrap.method) << "\n";
  out << "active " << (wrap.active ? "yes" : "no") << "\n";
  if (!wrap.visible) out << "visible no\n";
  out << "translation " << vector_text(wrap.translation) << "\n";
  const double per_si = radians_to_degrees(1.0);
  out << "xyz_body_rotation " << format_scaled(wrap.xyz_body_rotation.x(), per_si) << " "
      << format_scaled(wrap.xyz_body_rotation.y(), per_si) << " "
      << format_scaled(wrap.xyz_body_rotation.z(), per_si) << "\n";
  out << "endwrapobject\n";
}

}  // namespace

void write_joint_file(const Model& model, std::ostream& out, const std::string& muscle_file_name) {
  out << "/* SIMM joint file (later dialect: degrees for every rotation), written by ReconSim."
         " */\n\n";
  if (!model.name.empty()) out << "name " << model.name << "\n";
  out << "length_units " << model.length_units << "\n";
  out << "force_units " << model.force_units << "\n";
  if (!model.bone_path.empty()) out << "bone_path " << model.bone_path << "\n";
  if (!muscle_file_name.empty()) out << "muscle_file " << muscle_file_name << "\n";

  for (const Segment& segment : model.segments) {
    out << "\nbeginsegment " << segment.name << "\n";
    for (const std::string& bone : segment.bone_files) out << "bone " << bone << "\n";
    if (segment.has_bone_scales()) {
      // SIMM scales a segment's bones together; one scale per bone has no spelling.
      const Eigen::Vector3d scale = segment.bone_scale(0);
      for (std::size_t b = 1; b < segment.bone_files.size(); ++b) {
        if (segment.bone_scale(b) != scale) {
          throw std::invalid_argument(
              "cannot write segment " + segment.name +
              " to a SIMM joint file: its bones have different scale factors, and SIMM's "
              "'scale' applies to all of a segment's bones");
        }
      }
      out << "scale " << vector_text(scale) << "\n";
    }
    for (const Marker& marker : segment.markers) {
      out << "marker " << marker.name << " " << vector_text(marker.position);
      // SIMM's defaults (weight 1, neither fixed nor hidden) are left out.
      if (marker.weight != 1.0) out << " " << format_number(marker.weight);
      if (marker.fixed) out << " fixed";
      if (marker.hidden) out << " hidden";
      out << "\n";
    }
    out << "endsegment\n";
  }
  for (const Coordinate& c : model.coordinates) {
    const double s = coordinate_scale(c);
    out << "\nbegingencoord " << c.name << "\n";
    out << "range " << format_scaled(c.range_min, s) << " " << format_scaled(c.range_max, s)
        << "\n";
    out << "default_value " << format_scaled(c.default_value, s) << "\n";
    out << "clamped " << (c.clamped ? "yes" : "no") << "\n";
    if (c.locked) out << "locked yes\n";
    if (!c.keys.empty()) {
      out << "keys";
      for (const std::string& key : c.keys) out << " " << key;
      out << "\n";
    }
    out << "endgencoord\n";
  }
  for (const Joint& joint : model.joints) {
    out << "\nbeginjoint " << joint.name << "\n";
    out << "segments " << model.segments[joint.parent].name << " "
        << model.segments[joint.child].name << "\n";
    out << "order";
    for (JointStep step : joint.order) out << " " << to_string(step);
    out << "\n";
    for (int a = 0; a < 3; ++a) out << "axis" << a + 1 << " " << vector_text(joint.axes[a]) << "\n";
    for (int dof = 0; dof < kDofCount; ++dof) write_dof(out, model, dof, joint.dofs[dof]);
    out << "endjoint\n";
  }
  const std::vector<FunctionUnits> units = later_dialect_function_units(model);
  for (std::size_t f = 0; f < model.functions.size(); ++f) {
    const KinematicFunction& function = model.functions[f];
    const char* block = function_block(function.curve.kind());
    out << "\nbegin" << block << " " << function.name << "\n";
    write_points(out, function.curve, units[f].x_scale, units[f].y_scale);
    out << "end" << block << "\n";
  }
  for (const WrapObject& wrap : model.wrap_objects) write_wrap_object(out, model, wrap);
}

namespace {

const char* curve_block(MuscleCurve c) {
  switch (c) {
    case MuscleCurve::TendonForceLength:
      return "tendonforcelengthcurve";
    case MuscleCurve::ActiveForceLength:
      return "activeforcelengthcurve";
    case MuscleCurve::PassiveForceLength:
      return "passiveforcelengthcurve";
    case MuscleCurve::ForceVelocity:
      return "forcevelocitycurve";
  }
  return "";
}

void write_muscle(std::ostream& out, const Model& model, const Muscle& muscle) {
  out << "\nbeginmuscle " << muscle.name << "\n";
  if (!muscle.points.empty()) {
    out << "beginpoints\n";
    for (const PathPoint& point : muscle.points) {
      // A moving point's coordinate is its function of the joint file: `fN(GC)`.
      for (int axis = 0; axis < 3; ++axis) {
        if (axis > 0) out << " ";
        if (const auto& motion = point.moving[axis]) {
          out << model.functions[motion->function].name << "("
              << model.coordinates[motion->coordinate].name << ")";
        } else {
          out << format_number(point.position[axis]);
        }
      }
      out << " segment " << model.segments[point.segment].name;
      for (const CoordinateRange& range : point.ranges) {
        const Coordinate& c = model.coordinates[range.coordinate];
        const double s = coordinate_scale(c);
        out << " range " << c.name << " (" << format_scaled(range.min, s) << ", "
            << format_scaled(range.max, s) << ")";
      }
      out << "\n";
    }
    out << "endpoints\n";
  }
  if (!muscle.groups.empty() || muscle.name != "defaultmuscle") {
    out << "begingroups";
    for (const std::string& group : muscle.groups) out << " " << group;
    out << " endgroups\n";
  }
  // Each wrap explicitly: its object, its method and its range, in the order applied.
  for (const MuscleWrap& wrap : muscle.wraps) {
    out << "wrapobject " << model.wrap_objects[wrap.object].name << " " << to_string(wrap.method)
        << " range " << wrap.first << " " << wrap.last << "\n";
  }
  for (int p = 0; p < kMuscleParameterCount; ++p) {
    const auto parameter = static_cast<MuscleParameter>(p);
    if (const auto& value = muscle.parameter(parameter)) {
      const double per_si =
          parameter == MuscleParameter::PennationAngle ? radians_to_degrees(1.0) : 1.0;
      out << to_string(parameter) << " " << format_scaled(*value, per_si) << "\n";
    }
  }
  for (const auto& [name, value] : muscle.extra_parameters) {
    out << name << " " << format_number(value) << "\n";
  }
  if (muscle.model && !muscle.model->uses_curves()) {
    // SIMM's muscle is the Hill model on curves: a model of another kind is written
    // as its curves sampled, and says so.
    out << "/* " << muscle.name << " is a " << muscle.model->kind()
        << " muscle; SIMM holds it as the Hill model on its curves, sampled */\n";
  }
  for (int c = 0; c < kMuscleCurveCount; ++c) {
    const auto curve = static_cast<MuscleCurve>(c);
    if (const auto& f = muscle.curve(curve)) {
      out << "begin" << curve_block(curve) << "\n";
      write_points(out, *f, 1.0, 1.0);
      out << "end" << curve_block(curve) << "\n";
    }
  }
  out << "endmuscle\n";
}

}  // namespace

void write_muscle_file(const Model& model, std::ostream& out) {
  out << "/* SIMM muscle file (later dialect: degrees for every rotation), written by ReconSim."
         " */\n";
  if (model.default_muscle) write_muscle(out, model, *model.default_muscle);
  for (const Muscle& muscle : model.muscles) write_muscle(out, model, muscle);
}

SavedFiles save_model(const Model& model, const std::string& directory,
                      const std::string& base_name, bool overwrite) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) throw std::runtime_error("cannot create " + directory + ": " + error.message());
  SavedFiles files{(fs::path(directory) / (base_name + ".jnt")).string(),
                   (fs::path(directory) / (base_name + ".msl")).string(),
                   {}};
  if (!overwrite) {
    for (const std::string& path : {files.joint_file, files.muscle_file}) {
      if (fs::exists(path)) {
        throw std::runtime_error(path + " exists already; not replacing it");
      }
    }
  }
  // The bones made in this session (an osteotomy's fragments) go beside the joint file
  // under the names its segments list, first, so a joint file is never left naming a
  // bone that is not there.
  std::vector<std::pair<fs::path, const BoneMesh*>> bones;
  for (const Segment& segment : model.segments) {
    for (const std::string& bone : segment.bone_files) {
      const auto made = model.made_bones.find(bone);
      if (made == model.made_bones.end()) continue;
      const fs::path path = fs::path(bone).is_absolute() ? fs::path(bone)
                                                          : fs::path(directory) / bone;
      if (!overwrite && fs::exists(path)) {
        throw std::runtime_error(path.string() + " exists already; not replacing it");
      }
      bones.emplace_back(path, made->second.get());
    }
  }
  std::ostringstream joints, muscles;
  write_joint_file(model, joints, base_name + ".msl");
  write_muscle_file(model, muscles);
  for (const auto& [path, mesh] : bones) {
    fs::create_directories(path.parent_path(), error);
    if (error) {
      throw std::runtime_error("cannot create " + path.parent_path().string() + ": " +
                               error.message());
    }
    write_bone_file(*mesh, BoneFileFormat::Ascii1990, path.string());
    files.bone_files.push_back(path.string());
  }
  write_file_atomically(files.joint_file, joints.str());
  write_file_atomically(files.muscle_file, muscles.str());
  return files;
}

}  // namespace reconsim
