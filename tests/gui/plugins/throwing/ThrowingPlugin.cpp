#include "ThrowingPlugin.h"

#include <QLabel>
#include <stdexcept>

#include "reconsim/sdk/ModelSession.h"

namespace {
class ThrowingLabel : public QLabel {
 public:
  using QLabel::QLabel;

 protected:
  void mousePressEvent(QMouseEvent*) override { throw std::runtime_error("clicked (test)"); }
};
}  // namespace

QWidget* ThrowingPlugin::createToolWidget(reconsim::sdk::ModelSession* session, QWidget* parent) {
  auto* label = new ThrowingLabel(QStringLiteral("throws"), parent);
  label->setObjectName(QStringLiteral("throwingLabel"));
  QObject::connect(session, &reconsim::sdk::ModelSession::poseChanged, label,
                   [] { throw std::runtime_error("pose changed (test)"); });
  return label;
}
