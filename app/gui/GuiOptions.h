// How the graphical host was started (`reconsim [gui] [MODEL...] [options]`).
#pragma once

#include <QString>
#include <QStringList>

#include "reconsim/render/OsteotomyBones.h"
#include "reconsim/surgery/BoneCutter.h"

namespace reconsim::gui {

enum class RecoveryPolicy { Ask, Restore, Discard };

struct GuiOptions {
  QStringList models;       // opened at start; the shipped model when empty
  QString muscleFile;       // for a single model given as a .jnt file
  QStringList pluginPaths;  // --plugin-path, searched first
  QString recoveryFolder;   // empty: RecoveryStore::defaultFolder()
  int autosaveSeconds = 0;  // 0: RecoveryStore::defaultIntervalSeconds()
  RecoveryPolicy recovery = RecoveryPolicy::Ask;
  bool openDefaultModel = true;  // when `models` is empty
  // Print the time from process start to the first rendered frame, then quit.
  bool benchmarkStartup = false;
  QString screenshot;  // save the window to this PNG after the first frame, then quit
  // Where the window's layout and the recent files are kept: an INI file, or
  // (empty) the application's QSettings. Tests give their own, to start fresh.
  QString settingsFile;
  // Cuts the bones of the documents' osteotomies: the render layer's clipper.
  SegmentBoneCutter boneCutter = render::cut_segment_bones;
};

}  // namespace reconsim::gui
