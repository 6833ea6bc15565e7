// What a script run is given (ScriptOptions) and what it gives back (ScriptResult).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "reconsim/script/LuaLibrary.h"
#include "reconsim/surgery/BoneCutter.h"
#include "reconsim/surgery/Operation.h"
#include "reconsim/surgery/ProcedureScript.h"

namespace reconsim {

class Model;

struct ScriptOptions {
  std::string output_dir = "out";      // scripts write only below it; relative writes land in it
  std::vector<std::string> read_dirs;  // and read below these (plus the script's folder)
  double timeout_seconds = 60.0;       // wall clock, checked every few thousand instructions
  std::size_t max_memory_bytes = std::size_t{1} << 30;
  std::vector<std::string> arguments;  // the script's `arg` table (arg[1], ...)
  std::string default_model;           // what reconsim.load_default() loads
  // Cuts the bones in the osteotomies of the script's models (the program passes
  // render::cut_segment_bones); empty: the bones stay whole.
  SegmentBoneCutter bone_cutter;

  // Libraries of functions that layers above core/script add to the module (LuaLibrary.h),
  // e.g. the pictures of core/render/lua: a script sees only those its runner was given.
  std::vector<LuaLibrary> libraries;

  // Where print() and io.write() go; stdout when empty. A host shows them in its
  // console without redirecting the process's stdout.
  std::function<void(const std::string& text)> print;

  // The document a host has open, as reconsim.document() gives it to the script (a
  // copy: the host applies ScriptResult::document_operations to its own). Not owned.
  const Model* document = nullptr;
  std::string document_folder;  // of its joint file: bone files are found there
  ProcedureModelSource document_source;  // what a saved procedure of it loads
};

struct ScriptResult {
  bool ok = false;
  std::string error;  // "file:line: message" and a traceback when !ok
  // The operations the script applied to reconsim.document(), net of its undos, in
  // order (empty when it never asked for the document).
  std::vector<Operation> document_operations;
};

}  // namespace reconsim
