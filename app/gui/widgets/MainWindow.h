// The host's main window: the open models (one subwindow each, with its model
// browser), the tool docks, menus, settings, autosave and crash recovery.
// The documents and their undo stacks live in the Workspace (logic); this class
// only shows them and routes the user's commands.
#pragma once

#include <QElapsedTimer>
#include <QMainWindow>
#include <QMap>

#include "gui/GuiOptions.h"
#include "gui/logic/RecoveryStore.h"

class QMdiArea;
class QMdiSubWindow;
class QMenu;
class QTimer;
class QUndoGroup;

namespace reconsim::gui {

class ActiveSession;
class DocumentSession;
class PluginRegistry;
class Workspace;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  MainWindow(const GuiOptions& options, PluginRegistry& plugins, QWidget* parent = nullptr);
  ~MainWindow() override;

  Workspace* workspace() const { return workspace_; }
  ActiveSession* session() const { return session_; }
  RecoveryStore& recovery() { return recovery_; }
  // The widget a tool made, by plugin id (nullptr when the tool is not loaded).
  QWidget* toolWidget(const QString& id) const { return toolWidgets_.value(id); }

  // Without dialogs (tests): errors go to lastError() and the status bar, a
  // modified model is closed without asking, recoveries follow the options.
  void setInteractive(bool interactive) { interactive_ = interactive; }
  QString lastError() const { return lastError_; }

  DocumentSession* openModel(const QString& path, const QString& musclePath = QString());
  bool saveDocument(DocumentSession* document);
  bool saveDocumentAs(DocumentSession* document, const QString& jointFile);
  // Asks when modified (interactive); false when the user cancelled.
  bool closeDocument(DocumentSession* document);
  void autosaveNow();
  // Offers what a crashed run left in the recovery folder (by the policy given);
  // returns how many models were restored.
  int offerRecovery(RecoveryPolicy policy);
  void showDocumentsSideBySide();
  // File > Export: the current model's procedure as Lua, and its picture (PNG).
  bool exportProcedureTo(const QString& luaFile);
  bool exportImageTo(const QString& pngFile);

 signals:
  // Emitted once, when a tool first draws (or, without such a tool, when the window
  // is first shown): the start-up benchmark and --screenshot wait for it.
  void firstFrame();

 private slots:
  void onFirstFrame();

 protected:
  void closeEvent(QCloseEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void buildMenus();
  void loadTools();
  void addDocumentWindow(DocumentSession* document);
  void updateTitles();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void reportError(const QString& message);

  // Menu commands.
  void openDialog();
  void openFolderDialog();
  void saveCurrent();
  void saveCurrentAs();
  void exportProcedure();
  void exportImage();
  void runScript();
  void showAbout();
  void showPlugins();

  GuiOptions options_;
  PluginRegistry& plugins_;
  Workspace* workspace_;
  ActiveSession* session_;
  RecoveryStore recovery_;
  QMdiArea* mdi_;
  QUndoGroup* undoGroup_;
  QTimer* autosaveTimer_;
  QMenu* toolsMenu_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* scriptsMenu_ = nullptr;
  QMenu* editMenu_ = nullptr;
  QMap<QString, QWidget*> toolWidgets_;
  QMap<DocumentSession*, QMdiSubWindow*> windows_;
  bool interactive_ = true;
  bool firstFrameSeen_ = false;
  QString lastError_;
};

}  // namespace reconsim::gui
