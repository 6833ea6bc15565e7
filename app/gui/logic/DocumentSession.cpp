#include "gui/logic/DocumentSession.h"

#include <QDir>
#include <QFileInfo>
#include <atomic>
#include <stdexcept>

#include "gui/logic/OperationCommand.h"
#include "gui/logic/ProblemLog.h"
#include "gui/logic/ScriptCommand.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/OsimWriter.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Kinematics.h"

namespace reconsim::gui {

namespace {
std::atomic<int> nextSerial{1};

sdk::ModelChange toChange(const ModelPart& part) {
  using Kind = sdk::ModelChange::Kind;
  switch (part.kind) {
    case ModelPart::Kind::Muscle:
      return {Kind::Muscle, part.index};
    case ModelPart::Kind::Joint:
      return {Kind::Joint, part.index};
    case ModelPart::Kind::Function:
      return {Kind::Function, part.index};
    case ModelPart::Kind::Coordinate:
      return {Kind::Coordinate, part.index};
    case ModelPart::Kind::MuscleList:
      return {Kind::MuscleList, -1};
    case ModelPart::Kind::Kinematics:
      return {Kind::Kinematics, part.index};
    case ModelPart::Kind::Model:  // an osteotomy: new segment and joint, points moved
      return {Kind::Everything, -1};
  }
  return {};
}
}  // namespace

std::unique_ptr<DocumentSession> DocumentSession::open(const QString& path,
                                                       const QString& musclePath,
                                                       SegmentBoneCutter boneCutter) {
  LoadedModel loaded = load_model(path.toStdString(), musclePath.toStdString());
  return std::make_unique<DocumentSession>(
      std::move(loaded.model), QString::fromStdString(loaded.joint_file),
      QString::fromStdString(loaded.muscle_file), std::move(boneCutter));
}

DocumentSession::DocumentSession(Model model, QString jointFile, QString muscleFile,
                                 SegmentBoneCutter boneCutter)
    : surgery_(std::move(model), std::move(boneCutter)),
      state_(surgery_.model()),
      jointFile_(QFileInfo(jointFile).absoluteFilePath()),
      muscleFile_(muscleFile.isEmpty() ? QString() : QFileInfo(muscleFile).absoluteFilePath()),
      originJointFile_(jointFile_),
      originMuscleFile_(muscleFile_),
      serial_(nextSerial++) {
  evaluate_pose(surgery_.model(), state_);
  connect(&undoStack_, &QUndoStack::cleanChanged, this,
          [this](bool) { emit modifiedChanged(isModified()); });
}

DocumentSession::~DocumentSession() {
  // The commands point at this object; clear them before the members go, and
  // quietly: whoever listens to the stack may be going away too.
  undoStack_.blockSignals(true);
  undoStack_.clear();
  guarded(QStringLiteral("modelClosed"), [this] { emit modelClosed(); });
}

QString DocumentSession::modelName() const {
  const QString name = QString::fromStdString(model().name);
  return name.isEmpty() ? QFileInfo(jointFile_).completeBaseName() : name;
}

QString DocumentSession::modelFolder() const {
  return QFileInfo(jointFile_).absolutePath();
}

void DocumentSession::reevaluate() {
  evaluate_pose(surgery_.model(), state_);
}

void DocumentSession::setCoordinate(int coordinate, double value) {
  if (coordinate < 0 || coordinate >= static_cast<int>(state_.q.size())) return;
  state_.q[coordinate] = model().coordinates[coordinate].clamp(value);
  reevaluate();
  guarded(QStringLiteral("poseChanged"), [this] { emit poseChanged(); });
}

bool DocumentSession::apply(const Operation& operation, QString* error) {
  try {
    validate(surgery_.model(), surgery_.original(), operation);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  try {
    undoStack_.push(new OperationCommand(this, &surgery_, operation));
  } catch (const std::exception& e) {
    // Validation passed, so this is unexpected; the session left the model as it was.
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  return true;
}

bool DocumentSession::applyScript(const std::vector<Operation>& operations, const QString& text,
                                  QString* error) {
  if (operations.empty()) return true;
  try {
    SurgerySession trial = surgery_;
    for (const Operation& op : operations) trial.apply(op);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  undoStack_.push(new ScriptCommand(this, &surgery_, operations, text));
  return true;
}

DocumentSession::Defaults DocumentSession::coordinateDefaults() const {
  Defaults defaults;
  for (const Coordinate& c : model().coordinates) defaults.push_back(c.default_value);
  return defaults;
}

void DocumentSession::modelEditedByScript(const Defaults& before) {
  const Model& m = model();
  std::vector<double> q = state_.q;
  state_ = State(m);  // the muscle list may have changed
  for (std::size_t i = 0; i < q.size() && i < state_.q.size(); ++i) {
    const double now = m.coordinates[i].default_value;
    state_.q[i] = i < before.size() && before[i] != now ? now : q[i];
  }
  replan_kinematics(m, state_);
  if (selectedMuscle_ >= static_cast<int>(m.muscles.size())) {
    selectedMuscle_ = -1;
    selectedPoint_ = -1;
  }
  if (selectedMuscle_ >= 0 &&
      selectedPoint_ >= static_cast<int>(m.muscles[selectedMuscle_].points.size())) {
    selectedPoint_ = -1;
  }
  reevaluate();
  const sdk::ModelChange change{sdk::ModelChange::Kind::Everything, -1};
  guarded(QStringLiteral("modelChanged"), [&] { emit modelChanged(change); });
  guarded(QStringLiteral("poseChanged"), [this] { emit poseChanged(); });
  emit modifiedChanged(isModified());
}

void DocumentSession::modelEdited(const ModelPart& part) {
  const Model& m = model();
  if (part.kind == ModelPart::Kind::MuscleList) {
    // The muscle count changed: a new State, the pose kept.
    std::vector<double> q = state_.q;
    state_ = State(m);
    state_.q = q;
    if (selectedMuscle_ >= static_cast<int>(m.muscles.size())) {
      selectedMuscle_ = -1;
      selectedPoint_ = -1;
    }
  } else if (part.kind == ModelPart::Kind::Model || part.kind == ModelPart::Kind::Kinematics) {
    // The segments or joints changed (an osteotomy, its undo; a restored joint's
    // functions may depend on other coordinates): plan the joint walk again.
    replan_kinematics(m, state_);
  } else if (part.kind == ModelPart::Kind::Coordinate && part.index >= 0) {
    // A SetCoordinate is a recorded pose: undoing it returns the pose as well.
    state_.q[part.index] = m.coordinates[part.index].default_value;
  }
  if (selectedMuscle_ >= 0 &&
      selectedPoint_ >= static_cast<int>(m.muscles[selectedMuscle_].points.size())) {
    selectedPoint_ = -1;
  }
  reevaluate();
  const sdk::ModelChange change = toChange(part);
  guarded(QStringLiteral("modelChanged"), [&] { emit modelChanged(change); });
  guarded(QStringLiteral("poseChanged"), [this] { emit poseChanged(); });
  emit modifiedChanged(isModified());
}

void DocumentSession::setSelection(int muscle, int pathPoint) {
  if (muscle < 0 || muscle >= static_cast<int>(model().muscles.size())) {
    muscle = -1;
    pathPoint = -1;
  } else if (pathPoint >= static_cast<int>(model().muscles[muscle].points.size())) {
    pathPoint = -1;
  }
  if (muscle == selectedMuscle_ && pathPoint == selectedPoint_) return;
  selectedMuscle_ = muscle;
  selectedPoint_ = pathPoint < 0 ? -1 : pathPoint;
  guarded(QStringLiteral("selectionChanged"), [this] { emit selectionChanged(); });
}

void DocumentSession::reportProblem(const QString& toolId, const QString& message) {
  ProblemLog::instance().report(toolId, message);
}

bool DocumentSession::isModified() const {
  return forcedModified_ || !undoStack_.isClean();
}

void DocumentSession::setModified(bool modified) {
  forcedModified_ = modified;
  if (!modified) undoStack_.setClean();
  emit modifiedChanged(isModified());
}

void DocumentSession::save() {
  saveAs(jointFile_);
}

void DocumentSession::saveAs(const QString& jointFile) {
  const QFileInfo target(jointFile);
  // An OpenSim model is written back as one (OsimWriter.h); the session's files stay.
  if (target.suffix().compare(QLatin1String("osim"), Qt::CaseInsensitive) == 0) {
    export_osim(model(), target.absoluteFilePath().toStdString(), /*overwrite=*/true);
    forgetOriginIfOverwritten(target.absoluteFilePath(), QString());
    jointFile_ = target.absoluteFilePath();
    muscleFile_.clear();
    setModified(false);
    return;
  }
  const SavedFiles saved = save_model(model(), target.absolutePath().toStdString(),
                                      target.completeBaseName().toStdString(), true);
  forgetOriginIfOverwritten(QString::fromStdString(saved.joint_file),
                            QString::fromStdString(saved.muscle_file));
  jointFile_ = QFileInfo(QString::fromStdString(saved.joint_file)).absoluteFilePath();
  muscleFile_ = QFileInfo(QString::fromStdString(saved.muscle_file)).absoluteFilePath();
  setModified(false);
}

void DocumentSession::forgetOriginIfOverwritten(const QString& jointFile,
                                                const QString& muscleFile) {
  const auto same = [](const QString& a, const QString& b) {
    return !a.isEmpty() && !b.isEmpty() &&
           QFileInfo(a).absoluteFilePath() == QFileInfo(b).absoluteFilePath();
  };
  if (same(jointFile, originJointFile_) || same(jointFile, originMuscleFile_) ||
      same(muscleFile, originJointFile_) || same(muscleFile, originMuscleFile_)) {
    originJointFile_.clear();
    originMuscleFile_.clear();
  }
}

QString DocumentSession::procedure() const {
  return QString::fromStdString(surgery_.procedure());
}

void DocumentSession::setFiles(const QString& jointFile, const QString& muscleFile) {
  jointFile_ = jointFile;
  muscleFile_ = muscleFile;
  originJointFile_.clear();
  originMuscleFile_.clear();
}

}  // namespace reconsim::gui
