#pragma once

#include <string>
#include <vector>

namespace reconsim {

// A rigid body: one or more bones sharing a reference frame (section 3.2.1).
struct Segment {
  std::string name;
  std::vector<std::string> bone_files;  // as written in the joint file

  bool operator==(const Segment& other) const {
    return name == other.name && bone_files == other.bone_files;
  }
};

}  // namespace reconsim
