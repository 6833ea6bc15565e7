// A document's procedure as a script that runs on its own (File > Export
// procedure, and m:save_procedure of rs.document()): `reconsim run FILE --out DIR`
// loads the model the document was opened from, replays the edits and saves the
// operated model in DIR (surgery/ProcedureScript.h).
#pragma once

#include <QString>

#include "surgery/ProcedureScript.h"

namespace reconsim::gui {

class DocumentSession;

// The shipped model (as reconsim.load_default()) when the document was opened
// from it, so that the file runs on any machine; its files otherwise (none for a
// model restored from a crash).
ProcedureModelSource procedureSource(const DocumentSession& document);

// Throws std::invalid_argument when the document has no file to start from.
QString standaloneProcedure(const DocumentSession& document);

}  // namespace reconsim::gui
