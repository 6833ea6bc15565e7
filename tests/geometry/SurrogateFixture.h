// The shipped model and its surrogate bones: generated (about ten seconds, once per test
// program) for the test that compares them with the committed files, and read from the
// committed files (what users get) for the tests that measure them, which then stay fast when
// ctest runs each test in its own process.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/geometry/SurrogateBones.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ModelReader.h"

namespace reconsim::test {

inline const Model& shipped_model() {
  static const LoadedModel loaded = load_model(shipped_joint_file());
  return loaded.model;
}

inline const std::vector<SurrogateBone>& surrogate_bones() {
  static const std::vector<SurrogateBone> bones = make_surrogate_bones(shipped_model());
  return bones;
}

inline std::string committed_bone_dir() {
  return shipped_model_dir() + "/bones";
}

inline const std::vector<SurrogateBone>& committed_bones() {
  static const std::vector<SurrogateBone> bones = [] {
    std::vector<SurrogateBone> read;
    for (const SurrogateBoneSpec& spec : surrogate_bone_specs()) {
      read.push_back(
          SurrogateBone{spec.name, spec.segment,
                        read_bone_file(committed_bone_dir() + "/" + spec.name + ".asc")});
    }
    return read;
  }();
  return bones;
}

inline const SurrogateBone& surrogate(const std::string& name) {
  for (const SurrogateBone& bone : committed_bones()) {
    if (bone.name == name) return bone;
  }
  throw std::invalid_argument("no surrogate bone " + name);
}

}  // namespace reconsim::test
