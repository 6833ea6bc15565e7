// The functions that tell a script about its own run: reconsim.output_folder() and
// reconsim.document() (the model a host has open). ScriptRunner adds them to the
// module and collects what the script did to the document.
#pragma once

#include <vector>

#include "surgery/Operation.h"

struct lua_State;

namespace reconsim {

// Sets output_folder and document in the module table at stack index `module`.
void add_run_functions(lua_State* L, int module);

// The operations the script applied to reconsim.document(), net of its undos
// (none when it never asked for the document).
std::vector<Operation> document_operations(lua_State* L);

}  // namespace reconsim
