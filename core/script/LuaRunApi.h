// The functions that tell a script about its own run: reconsim.output_folder() and
// reconsim.document() (the model a host has open), and what the script did to the
// document, which ScriptRunner hands back to the host.
#pragma once

#include <vector>

#include "reconsim/surgery/Operation.h"

struct lua_State;

namespace reconsim {

namespace lua {
int output_folder(lua_State* L);  // reconsim.output_folder()
int document(lua_State* L);       // reconsim.document()
}  // namespace lua

// The operations the script applied to reconsim.document(), net of its undos
// (none when it never asked for the document).
std::vector<Operation> document_operations(lua_State* L);

}  // namespace reconsim
