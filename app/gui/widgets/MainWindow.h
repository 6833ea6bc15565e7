// The host's main window: the model viewer in the middle, the open models (one
// tab each, with its model browser) and the other tools in one tabbed dock area
// beside it, menus, settings, autosave and crash recovery.
// The documents and their undo stacks live in the Workspace (logic); this class
// only shows them and routes the user's commands.
//
// The layout: the first start (and Window > Reset layout) fills the screen with
// the default one (applyDefaultLayout); closing the window saves the layout in
// the settings and the next start restores it.
#pragma once

#include <QElapsedTimer>
#include <QMainWindow>
#include <QList>
#include <QMap>
#include <memory>

#include "gui/GuiOptions.h"
#include "gui/logic/RecoveryStore.h"

class QAction;
class QDockWidget;
class QMdiArea;
class QMdiSubWindow;
class QMenu;
class QSettings;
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

  // The tool that is the central widget when it is loaded: the model viewer. The
  // model browsers and every other tool share one tabbed dock area beside it.
  static const QString& mainViewTool();
  // Window > Reset layout: the docks as at the first start, the window filling
  // the screen.
  void resetLayout();
  // Whether the layout came from the settings (false at the first start).
  bool layoutRestored() const { return layoutRestored_; }
  // Shows the window: maximized at the first start, as saved otherwise.
  void showAsAtStart();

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
  // Scripts > Run once the files are chosen: `script` on the current model, its
  // edits of rs.document() one undo step, what it prints in the Lua console.
  bool runScriptFile(const QString& script, const QString& outputFolder);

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
  // The settings of options_.settingsFile, or the application's.
  std::unique_ptr<QSettings> settings() const;
  void applyDefaultLayout();
  // The dock's Tools menu entry (before `before`, or last).
  void addToolsMenuEntry(QDockWidget* dock, QAction* before = nullptr);
  bool restoreLayout();
  void saveLayout();
  void fillScreen();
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
  QDockWidget* modelsDock_ = nullptr;   // the MDI area, when the viewer is central
  QDockWidget* undoDock_ = nullptr;
  QDockWidget* consoleDock_ = nullptr;
  QList<QDockWidget*> tabbedDocks_;     // the shared dock area's, in tab order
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
  bool layoutRestored_ = false;
  QString lastError_;
};

}  // namespace reconsim::gui
