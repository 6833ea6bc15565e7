// Writer of SIMM joint and muscle files in the later dialect (degrees). The output
// reads back into an equal model, keeps inheritance from the default muscle, and
// is byte-for-byte the same each time the same model is written.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "reconsim/io/AtomicFile.h"  // write_file_atomically, which save_model uses, for its callers
#include "reconsim/model/Model.h"

namespace reconsim {

void write_joint_file(const Model& model, std::ostream& out,
                      const std::string& muscle_file_name = "");
void write_muscle_file(const Model& model, std::ostream& out);

struct SavedFiles {
  std::string joint_file;
  std::string muscle_file;
  std::vector<std::string> bone_files;  // the made bones written (Model::made_bones)
};

// Writes DIR/BASE.jnt and DIR/BASE.msl (creating DIR), and each made bone a segment
// lists (Model::made_bones, an osteotomy's fragments) as a SIMM bone file at DIR/NAME. Each file is written to a
// temporary name and renamed, so a failed save never destroys an existing file.
// Refuses (std::runtime_error) to replace existing files unless `overwrite`.
SavedFiles save_model(const Model& model, const std::string& directory,
                      const std::string& base_name, bool overwrite = false);

}  // namespace reconsim
