#include "reconsim/surgery/ProcedureScript.h"

#include <stdexcept>

#include "reconsim/surgery/Operation.h"

namespace reconsim {

std::string standalone_procedure(const SurgerySession& session,
                                 const ProcedureModelSource& source) {
  if (!source.shipped_default && source.model_file.empty()) {
    throw std::invalid_argument(
        "this procedure's model was never read from a file, so a replay could not load it: "
        "save the model first");
  }
  std::string load = "reconsim.load_default()";
  if (!source.shipped_default) {
    load = "reconsim.load(" + lua_quoted(source.model_file);
    if (!source.muscle_file.empty()) load += ", " + lua_quoted(source.muscle_file);
    load += ")";
  }
  // The body is m:procedure(): its header line first, then one line an operation.
  const std::string body = session.procedure();
  const std::size_t header_end = body.find('\n') + 1;
  std::string text = body.substr(0, header_end);
  text +=
      "-- Replay: reconsim run THIS_FILE --out DIR  (the operated model is saved in DIR)\n";
  if (!source.shipped_default) {
    text += "-- The model is read from its folder: give it with --read FOLDER if the sandbox "
            "asks.\n";
  }
  text += "local m = " + load + "\n";
  text += body.substr(header_end);
  text += "m:save(\".\")\n";
  text += "return m\n";
  return text;
}

}  // namespace reconsim
