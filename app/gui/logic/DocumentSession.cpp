#include "gui/logic/DocumentSession.h"

#include <QDir>
#include <QFileInfo>
#include <QStringList>
#include <atomic>
#include <stdexcept>

#include "gui/logic/OperationCommand.h"
#include "gui/logic/ProblemLog.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/OsimWriter.h"
#include "reconsim/model/Evaluation.h"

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
    case ModelPart::Kind::WrapObject:  // tools have no finer notice of a wrap object
      return {Kind::Everything, -1};
  }
  return {};
}

// What tools hear of an undo step: the part its operations change when they all
// change the same one (a single edit, several on one muscle), otherwise everything.
sdk::ModelChange changeOf(const std::vector<ModelPart>& parts) {
  for (const ModelPart& part : parts) {
    if (part.kind != parts.front().kind || part.index != parts.front().index) {
      return {sdk::ModelChange::Kind::Everything, -1};
    }
  }
  return parts.empty() ? sdk::ModelChange{} : toChange(parts.front());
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
    const sdk::ModelChange change = toChange(part_changed_by(surgery_.model(), operation));
    // The undo history shows the edit as its line of Lua: the same text the
    // exported procedure has.
    const QString text = QString::fromStdString(to_lua(surgery_.model(), operation));
    undoStack_.push(new OperationCommand(this, {operation}, text, change));
  } catch (const std::exception& e) {
    // Validation passed, so this is unexpected; the session left the model as it was.
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  return true;
}

bool DocumentSession::applyAsOneStep(const std::vector<Operation>& operations,
                                     const QString& label, QString* error) {
  std::vector<ModelPart> parts;
  if (!tryOperations(operations, &parts, error)) return false;
  if (operations.empty()) return true;
  undoStack_.push(new OperationCommand(this, operations, label.isEmpty() ? luaLines(operations) : label,
                                       changeOf(parts)));
  return true;
}

bool DocumentSession::applyScript(const std::vector<Operation>& operations, const QString& text,
                                  QString* error) {
  if (!tryOperations(operations, nullptr, error)) return false;
  if (operations.empty()) return true;
  undoStack_.push(new OperationCommand(this, operations, text,
                                       sdk::ModelChange{sdk::ModelChange::Kind::Everything, -1}));
  return true;
}

bool DocumentSession::tryOperations(const std::vector<Operation>& operations,
                                    std::vector<ModelPart>* parts, QString* error) const {
  try {
    SurgerySession trial = surgery_;
    for (const Operation& op : operations) {
      if (parts) parts->push_back(part_changed_by(trial.model(), op));
      trial.apply(op);
    }
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  return true;
}

QString DocumentSession::luaLines(const std::vector<Operation>& operations) const {
  // Each line on the model as it is when the line runs (units follow coordinates).
  SurgerySession trial = surgery_;
  QStringList lines;
  for (const Operation& op : operations) {
    lines += QString::fromStdString(to_lua(trial.model(), op));
    trial.apply(op);
  }
  return lines.join(QStringLiteral("; "));
}

void DocumentSession::redoOperations(const std::vector<Operation>& operations, bool firstTime,
                                     const sdk::ModelChange& change) {
  for (const Operation& op : operations) {
    if (firstTime) {
      surgery_.apply(op, state_);
    } else {
      surgery_.redo(state_);
    }
  }
  edited(change);
}

void DocumentSession::undoOperations(std::size_t count, const sdk::ModelChange& change) {
  for (std::size_t i = 0; i < count; ++i) surgery_.undo(state_);
  edited(change);
}

void DocumentSession::edited(const sdk::ModelChange& change) {
  const Model& m = model();
  if (selectedMuscle_ >= static_cast<int>(m.muscles.size())) {
    selectedMuscle_ = -1;
    selectedPoint_ = -1;
  }
  if (selectedMuscle_ >= 0 &&
      selectedPoint_ >= static_cast<int>(m.muscles[selectedMuscle_].points.size())) {
    selectedPoint_ = -1;
  }
  reevaluate();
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
