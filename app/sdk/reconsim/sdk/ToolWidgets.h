// What the tool widgets share, so that each tool does not write it again: the
// scroll area a tool sits in, the line where it reports an edit that was refused,
// and applying an edit with the refusal shown there.
#pragma once

#include <QString>

#include "reconsim/sdk/SdkExport.h"
#include "reconsim/surgery/Operation.h"

class QLabel;
class QScrollArea;
class QWidget;

namespace reconsim::sdk {

class ModelSession;

// A scroll area for a tool's widget (named `objectName`, for tests and styles). A
// tool whose controls need more room than a dock beside the viewer has goes in
// one, so that the dock can be small: the area has a small minimum of its own, not
// the tool's, so a small dock does not force the window wider. The caller makes
// its widget with the area as parent and hands it to setWidget().
RECONSIM_SDK_EXPORT QScrollArea* newToolScrollArea(const QString& objectName, QWidget* parent);

// A word-wrapped label in the tools' error color, empty until an error is shown.
RECONSIM_SDK_EXPORT QLabel* newErrorLabel(const QString& objectName, QWidget* parent);

// Applies `operation` through the session (one undoable edit). On success the
// error label is cleared and true returned; when the session refuses the edit its
// message goes in `errorLabel`, the model is unchanged and false is returned (the
// tool then shows the model's values again in its fields).
RECONSIM_SDK_EXPORT bool applyOrReport(ModelSession* session, const reconsim::Operation& operation,
                                       QLabel* errorLabel);

}  // namespace reconsim::sdk
