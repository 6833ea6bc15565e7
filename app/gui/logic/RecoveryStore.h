// Autosave and crash recovery. Each modified document is written, every few
// minutes, to its own folder under the recovery folder:
//   <recovery>/<pid>-<serial>/model.jnt, model.msl   the current model
//                            procedure.lua          the edits since it was opened
//                            info.json              where the user's files are
// A clean save or close removes the folder. Folders whose process is no longer
// running are what a crash left behind: the next start offers them back.
#pragma once

#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

#include "reconsim/surgery/BoneCutter.h"

namespace reconsim::gui {

class DocumentSession;

struct RecoveryEntry {
  QString folder;
  QString name;       // the model's name
  QString jointFile;  // the user's files the model came from
  QString muscleFile;
  QString savedAt;  // ISO time of the autosave
};

class RecoveryStore {
 public:
  // $RECONSIM_RECOVERY_DIR, else <AppDataLocation>/recovery.
  static QString defaultFolder();
  // $RECONSIM_AUTOSAVE_SECONDS, else 180 (three minutes).
  static int defaultIntervalSeconds();

  explicit RecoveryStore(QString folder = defaultFolder());
  const QString& folder() const { return folder_; }

  // Writes the document's model, procedure and info (each file through a
  // temporary file and a rename). Throws std::exception on a write error.
  void autosave(const DocumentSession& document);
  // Forgets the document's autosave (after it was saved or closed clean).
  void discard(const DocumentSession& document);

  // What earlier, ended processes left behind, oldest first.
  std::vector<RecoveryEntry> pending() const;
  // The model of an entry as a modified document named by the user's files;
  // throws when the saved files cannot be read. The entry is removed. Its
  // osteotomies cut bones with `boneCutter`, as an opened document's do.
  std::unique_ptr<DocumentSession> restore(const RecoveryEntry& entry,
                                          const SegmentBoneCutter& boneCutter);
  void remove(const RecoveryEntry& entry);

 private:
  QString documentFolder(const DocumentSession& document) const;
  QString folder_;
};

}  // namespace reconsim::gui
