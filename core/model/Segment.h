#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace reconsim {

// A named point fixed in a segment's frame: an anatomical landmark that procedures
// place cuts and axes by (the sacroiliac joint, the acetabular roof), or a motion
// capture marker. SIMM's joint file writes it inside the segment block:
// `marker NAME x y z [weight] [fixed|hidden|visible]`.
struct Marker {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // in the segment's frame
  double weight = 1.0;   // SIMM's weight for fitting the model to measured markers
  bool fixed = false;    // "fixed": not moved when the model is fitted
  bool hidden = false;   // "hidden": not drawn

  bool operator==(const Marker& other) const {
    return name == other.name && position == other.position && weight == other.weight &&
           fixed == other.fixed && hidden == other.hidden;
  }
};

// A rigid body: one or more bones sharing a reference frame (section 3.2.1).
struct Segment {
  Segment() = default;
  Segment(std::string segment_name, std::vector<std::string> bones = {},
          std::vector<Marker> segment_markers = {})
      : name(std::move(segment_name)),
        bone_files(std::move(bones)),
        markers(std::move(segment_markers)) {}

  std::string name;
  std::vector<std::string> bone_files;  // as written in the joint file
  // How each bone file's vertices are scaled along the segment's x, y and z before
  // use (OpenSim's Mesh scale_factors, SIMM's segment `scale`), index for index with
  // bone_files; a bone past the end of this list is not scaled.
  std::vector<Eigen::Vector3d> bone_scales;
  std::vector<Marker> markers;

  Eigen::Vector3d bone_scale(std::size_t bone) const {
    return bone < bone_scales.size() ? bone_scales[bone] : Eigen::Vector3d::Ones();
  }
  // Whether any bone is scaled by other than 1 1 1.
  bool has_bone_scales() const {
    for (const Eigen::Vector3d& s : bone_scales) {
      if (s != Eigen::Vector3d::Ones()) return true;
    }
    return false;
  }

  bool operator==(const Segment& other) const {
    if (name != other.name || bone_files != other.bone_files || markers != other.markers) {
      return false;
    }
    for (std::size_t i = 0; i < bone_files.size(); ++i) {
      if (bone_scale(i) != other.bone_scale(i)) return false;
    }
    return true;
  }
};

}  // namespace reconsim
