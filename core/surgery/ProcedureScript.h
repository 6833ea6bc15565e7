// A procedure as a script that runs on its own: `reconsim run saved.lua
// --out DIR` loads the model the procedure was made on, replays each operation and
// saves the operated model into DIR (model.jnt, model.msl and any made bones). m:save_procedure, the GUI's File >
// Export procedure and a study's record all write this form; m:procedure() is the
// operations alone, for replaying onto a model a script already holds.
#pragma once

#include <string>

#include "reconsim/surgery/SurgerySession.h"

namespace reconsim {

// Which model a procedure starts from, as the script will load it.
struct ProcedureModelSource {
  bool shipped_default = false;  // reconsim.load_default()
  std::string model_file;        // else reconsim.load(model_file [, muscle_file]):
  std::string muscle_file;       // a .jnt (with its .msl) or an .osim, absolute paths
};

// The script: a header, the load line, the operations on `m`, then m:save(".")
// and `return m` (so that dofile() of it gives the model too). Throws
// std::invalid_argument when the source names no file and is not the default.
std::string standalone_procedure(const SurgerySession& session, const ProcedureModelSource& source);

}  // namespace reconsim
