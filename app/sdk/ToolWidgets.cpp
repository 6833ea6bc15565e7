#include "reconsim/sdk/ToolWidgets.h"

#include <QLabel>
#include <QScrollArea>

#include "reconsim/sdk/ModelSession.h"

namespace reconsim::sdk {

namespace {
constexpr QSize kMinimumDockSize(40, 40);  // pixels
const char* const kErrorStyle = "color: #b00020";
}  // namespace

QScrollArea* newToolScrollArea(const QString& objectName, QWidget* parent) {
  auto* scroll = new QScrollArea(parent);
  scroll->setObjectName(objectName);
  scroll->setWidgetResizable(true);
  scroll->setMinimumSize(kMinimumDockSize);
  return scroll;
}

QLabel* newErrorLabel(const QString& objectName, QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setObjectName(objectName);
  label->setWordWrap(true);
  label->setStyleSheet(QLatin1String(kErrorStyle));
  return label;
}

bool applyOrReport(ModelSession* session, const reconsim::Operation& operation,
                   QLabel* errorLabel) {
  QString error;
  if (!session->apply(operation, &error)) {
    errorLabel->setText(error);
    return false;
  }
  errorLabel->clear();
  return true;
}

}  // namespace reconsim::sdk
