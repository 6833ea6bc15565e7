// A document's procedure as a script that runs on its own (File > Export
// procedure, and m:save_procedure of rs.document()): `reconsim run FILE --out DIR`
// loads the model the document's edits start from, replays the edits and saves
// the operated model in DIR (surgery/ProcedureScript.h).
#pragma once

#include <QString>

#include "reconsim/surgery/ProcedureScript.h"

namespace reconsim::gui {

class DocumentSession;

// The shipped model (as reconsim.load_default()) when the document was opened
// from it, so that the file runs on any machine; the files it was opened from
// otherwise. Neither (an empty source) when those files no longer hold the
// starting model: saved over, or a model restored from a crash.
ProcedureModelSource procedureSource(const DocumentSession& document);

// Writes the procedure to `luaFile`. When the document's starting model is in no
// file any more, it is written beside the script first (FILE_start/model.jnt and
// .msl, inside the script's folder, so `reconsim run` may read it) and the script
// loads that. Throws std::exception with a message for the user.
void writeStandaloneProcedure(const DocumentSession& document, const QString& luaFile);

}  // namespace reconsim::gui
