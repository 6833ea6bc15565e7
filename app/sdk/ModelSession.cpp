#include "reconsim/sdk/ModelSession.h"

namespace reconsim::sdk {

namespace {
// Queued connections (and QVariant) need the type registered once.
const int kModelChangeType = qRegisterMetaType<ModelChange>("reconsim::sdk::ModelChange");
}  // namespace

ModelSession::ModelSession(QObject* parent) : QObject(parent) {
  (void)kModelChangeType;
}

ModelSession::~ModelSession() = default;

}  // namespace reconsim::sdk
