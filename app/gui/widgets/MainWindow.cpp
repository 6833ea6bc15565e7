#include "gui/widgets/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoGroup>
#include <QUndoView>
#include <algorithm>

#include "gui/logic/ActiveSession.h"
#include "gui/logic/DocumentScript.h"
#include "gui/logic/DocumentSession.h"
#include "gui/logic/ProcedureExport.h"
#include "common/PluginRegistry.h"
#include "gui/logic/ProblemLog.h"
#include "gui/logic/Workspace.h"
#include "gui/widgets/LuaConsole.h"
#include "gui/widgets/ModelBrowser.h"
#include "gui/widgets/PluginsDialog.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/sdk/ToolPlugin.h"
#include "reconsim/render/Render.h"

namespace reconsim::gui {

namespace {
constexpr int kMaxRecentFiles = 8;
// Saved with the layout: a layout saved by a version with other docks is not
// restored (2: the viewer became the central widget).
constexpr int kLayoutVersion = 2;
const char* const kRecentKey = "recentFiles";
}  // namespace

MainWindow::MainWindow(const GuiOptions& options, PluginRegistry& plugins, QWidget* parent)
    : QMainWindow(parent),
      options_(options),
      plugins_(plugins),
      workspace_(new Workspace(this)),
      session_(new ActiveSession(workspace_, this)),
      recovery_(options.recoveryFolder.isEmpty() ? RecoveryStore::defaultFolder()
                                                 : options.recoveryFolder),
      mdi_(new QMdiArea(this)),
      undoGroup_(new QUndoGroup(this)),
      autosaveTimer_(new QTimer(this)) {
  setObjectName(QStringLiteral("mainWindow"));
  setWindowTitle(tr("ReconSim"));
  setDockOptions(dockOptions() | QMainWindow::GroupedDragging);
  // The tools' tabs run down the window's right edge: seven names fit there
  // whole, where tabs across a 560 pixel wide dock are cut short.
  setTabPosition(Qt::RightDockWidgetArea, QTabWidget::East);
  mdi_->setObjectName(QStringLiteral("documents"));
  mdi_->setViewMode(QMdiArea::TabbedView);
  mdi_->setTabsClosable(true);
  mdi_->setDocumentMode(true);
  connect(mdi_, &QMdiArea::subWindowActivated, this, [this](QMdiSubWindow* window) {
    if (!window) return;
    const DocumentSession* d = windows_.key(window, nullptr);
    if (d) workspace_->setCurrent(const_cast<DocumentSession*>(d));
  });
  connect(workspace_, &Workspace::currentChanged, this, [this](DocumentSession* d) {
    undoGroup_->setActiveStack(d ? d->undoStack() : nullptr);
    if (d && windows_.contains(d) && mdi_->activeSubWindow() != windows_[d]) {
      mdi_->setActiveSubWindow(windows_[d]);
    }
    updateTitles();
  });
  connect(&ProblemLog::instance(), &ProblemLog::reported, this,
          [this](const QString& line) { statusBar()->showMessage(line, 10000); });

  undoDock_ = new QDockWidget(tr("Undo history"), this);
  undoDock_->setObjectName(QStringLiteral("dock.undoHistory"));
  undoDock_->setWidget(new QUndoView(undoGroup_, undoDock_));

  consoleDock_ = new QDockWidget(tr("Lua console"), this);
  consoleDock_->setObjectName(QStringLiteral("dock.luaConsole"));
  consoleDock_->setWidget(new LuaConsole(workspace_, consoleDock_));
  addDockWidget(Qt::BottomDockWidgetArea, undoDock_);
  addDockWidget(Qt::BottomDockWidgetArea, consoleDock_);
  undoDock_->hide();
  consoleDock_->hide();

  buildMenus();
  QAction* history = undoDock_->toggleViewAction();
  history->setText(tr("Undo &history"));
  editMenu_->addSeparator();
  editMenu_->addAction(history);
  scriptsMenu_->addAction(consoleDock_->toggleViewAction());
  loadTools();
  // The viewer is the window's middle; without it, the model browsers are.
  if (QWidget* viewer = toolWidgets_.value(mainViewTool())) {
    setCentralWidget(viewer);
    modelsDock_ = new QDockWidget(tr("Models"), this);
    modelsDock_->setObjectName(QStringLiteral("dock.models"));
    modelsDock_->setWidget(mdi_);
    addDockWidget(Qt::RightDockWidgetArea, modelsDock_);
    tabbedDocks_.prepend(modelsDock_);
    addToolsMenuEntry(modelsDock_, toolsMenu_->actions().value(0));
  } else {
    setCentralWidget(mdi_);
  }

  const int seconds = options_.autosaveSeconds > 0 ? options_.autosaveSeconds
                                                   : RecoveryStore::defaultIntervalSeconds();
  autosaveTimer_->setInterval(seconds * 1000);
  connect(autosaveTimer_, &QTimer::timeout, this, &MainWindow::autosaveNow);
  autosaveTimer_->start();

  layoutRestored_ = restoreLayout();
  if (!layoutRestored_) {
    fillScreen();
    applyDefaultLayout();
  }
  statusBar()->showMessage(tr("%1 tool(s) loaded").arg(plugins_.loadedCount()), 5000);
}

const QString& MainWindow::mainViewTool() {
  static const QString id = QStringLiteral("viewer");
  return id;
}

std::unique_ptr<QSettings> MainWindow::settings() const {
  if (options_.settingsFile.isEmpty()) return std::make_unique<QSettings>();
  return std::make_unique<QSettings>(options_.settingsFile, QSettings::IniFormat);
}

void MainWindow::fillScreen() {
  QScreen* screen = this->screen() ? this->screen() : QGuiApplication::primaryScreen();
  if (screen) setGeometry(screen->availableGeometry());
}

void MainWindow::applyDefaultLayout() {
  // Taken out and put back: addDockWidget does not move a dock that is already
  // in a tab group or floating.
  for (QDockWidget* dock : findChildren<QDockWidget*>()) {
    dock->setFloating(false);
    removeDockWidget(dock);
  }
  QDockWidget* first = nullptr;
  for (QDockWidget* dock : tabbedDocks_) {
    addDockWidget(Qt::RightDockWidgetArea, dock);
    if (first) tabifyDockWidget(first, dock);
    else first = dock;
    dock->show();
  }
  // Opened from the Edit and Scripts menus, below the viewer.
  for (QDockWidget* dock : {undoDock_, consoleDock_}) {
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    dock->hide();
  }
  if (!first) return;
  first->raise();
  // Room for a tool's forms and plots; the viewer keeps the rest (two thirds of
  // a 1600 pixel wide screen). The same on every wide screen, so that the README's
  // 1600x1000 picture is what such a screen shows.
  const int toolWidth = std::min(560, width() * 40 / 100);
  resizeDocks({first}, {toolWidth}, Qt::Horizontal);
}

bool MainWindow::restoreLayout() {
  const auto s = settings();
  const QByteArray geometry = s->value(QStringLiteral("window/geometry")).toByteArray();
  const QByteArray state = s->value(QStringLiteral("window/state")).toByteArray();
  if (geometry.isEmpty() || !restoreGeometry(geometry)) return false;
  // A state saved by an older layout (another version) is not used.
  if (!restoreState(state, kLayoutVersion)) {
    applyDefaultLayout();
  }
  return true;
}

void MainWindow::saveLayout() {
  const auto s = settings();
  s->setValue(QStringLiteral("window/geometry"), saveGeometry());
  s->setValue(QStringLiteral("window/state"), saveState(kLayoutVersion));
}

void MainWindow::resetLayout() {
  if (!isMaximized()) fillScreen();
  applyDefaultLayout();
}

void MainWindow::showAsAtStart() {
  if (layoutRestored_) {
    show();
  } else {
    showMaximized();
  }
}

MainWindow::~MainWindow() {
  // Tool widgets hold the session; they go before it (children are deleted after
  // this body, members' QObjects with them, in reverse order of creation).
  for (QWidget* w : toolWidgets_) delete w;
  toolWidgets_.clear();
  // The documents go while this window is still whole (they would otherwise go
  // with the workspace, among the children, after this object's members).
  for (const auto& d : workspace_->documents()) disconnect(d.get(), nullptr, this, nullptr);
  delete session_;
  delete workspace_;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open model..."), this, &MainWindow::openDialog, QKeySequence::Open);
  file->addAction(tr("Open &folder..."), this, &MainWindow::openFolderDialog);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction(tr("&Save"), this, &MainWindow::saveCurrent, QKeySequence::Save);
  file->addAction(tr("Save &as..."), this, &MainWindow::saveCurrentAs, QKeySequence::SaveAs);
  file->addAction(tr("Export &procedure as Lua..."), this, &MainWindow::exportProcedure);
  file->addAction(tr("Export &image..."), this, &MainWindow::exportImage);
  file->addSeparator();
  QAction* close = file->addAction(
      tr("&Close model"), this,
      [this] {
        if (workspace_->current()) closeDocument(workspace_->current());
      },
      QKeySequence::Close);
  close->setObjectName(QStringLiteral("action.closeModel"));
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  editMenu_ = edit;
  QAction* undo = undoGroup_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setObjectName(QStringLiteral("action.undo"));
  QAction* redo = undoGroup_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  redo->setObjectName(QStringLiteral("action.redo"));
  edit->addAction(undo);
  edit->addAction(redo);

  toolsMenu_ = menuBar()->addMenu(tr("&Tools"));

  QMenu* scripts = menuBar()->addMenu(tr("&Scripts"));
  scriptsMenu_ = scripts;
  scripts->addAction(tr("&Run Lua script on the current model..."), this, &MainWindow::runScript);

  QMenu* window = menuBar()->addMenu(tr("&Window"));
  window->addAction(tr("Models side by side"), this, &MainWindow::showDocumentsSideBySide);
  window->addAction(tr("Models as tabs"), this,
                    [this] { mdi_->setViewMode(QMdiArea::TabbedView); });
  window->addSeparator();
  QAction* reset = window->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);
  reset->setObjectName(QStringLiteral("action.resetLayout"));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Plugins..."), this, &MainWindow::showPlugins);
  help->addAction(tr("&About ReconSim"), this, &MainWindow::showAbout);
}

void MainWindow::loadTools() {
  for (const PluginRecord& record : plugins_.plugins()) {
    if (!record.loaded) continue;
    QWidget* widget = nullptr;
    const bool ok =
        guarded(record.name, [&] { widget = record.tool->createToolWidget(session_, nullptr); });
    if (!ok || !widget) {
      if (ok) ProblemLog::instance().report(record.name, tr("made no tool window"));
      continue;
    }
    toolWidgets_.insert(record.id, widget);
    if (record.id != mainViewTool()) {
      // Every tool goes to the shared tab area (applyDefaultLayout); the user may
      // move it, and the saved layout keeps that.
      auto* dock = new QDockWidget(record.name, this);
      dock->setObjectName(QStringLiteral("tool.") + record.id);
      dock->setWidget(widget);
      addDockWidget(Qt::RightDockWidgetArea, dock);
      addToolsMenuEntry(dock);
      tabbedDocks_ += dock;
    }
    // A tool that draws says so with a frameRendered() signal (by name, so the
    // SDK needs no such method); the first one is the start-up's end.
    if (widget->metaObject()->indexOfSignal("frameRendered()") >= 0) {
      connect(widget, SIGNAL(frameRendered()), this, SLOT(onFirstFrame()));
    }
  }
  if (toolWidgets_.isEmpty()) {
    QTimer::singleShot(0, this, &MainWindow::onFirstFrame);
  }
}

void MainWindow::addToolsMenuEntry(QDockWidget* dock, QAction* before) {
  QAction* toggle = dock->toggleViewAction();
  toolsMenu_->insertAction(before, toggle);
  // Opened from the menu, a tool comes to the front of its tab group.
  connect(toggle, &QAction::triggered, dock, [dock](bool open) {
    if (open) dock->raise();
  });
}

void MainWindow::onFirstFrame() {
  if (firstFrameSeen_) return;
  firstFrameSeen_ = true;
  emit firstFrame();
}

DocumentSession* MainWindow::openModel(const QString& path, const QString& musclePath) {
  std::unique_ptr<DocumentSession> document;
  try {
    document = DocumentSession::open(path, musclePath, options_.boneCutter);
  } catch (const std::exception& error) {
    reportError(QString::fromUtf8(error.what()));
    return nullptr;
  }
  DocumentSession* d = document.get();
  addDocumentWindow(d);
  workspace_->add(std::move(document));
  addRecentFile(d->jointFile());
  return d;
}

void MainWindow::addDocumentWindow(DocumentSession* document) {
  undoGroup_->addStack(document->undoStack());
  auto* browser = new ModelBrowser(document);
  browser->setObjectName(QStringLiteral("modelBrowser"));
  QMdiSubWindow* window = mdi_->addSubWindow(browser);
  window->setAttribute(Qt::WA_DeleteOnClose, false);
  window->installEventFilter(this);
  windows_.insert(document, window);
  connect(document, &DocumentSession::modifiedChanged, this, &MainWindow::updateTitles);
  if (mdi_->viewMode() == QMdiArea::TabbedView) {
    window->showMaximized();
  } else {
    window->show();
  }
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Close) {
    auto* window = qobject_cast<QMdiSubWindow*>(watched);
    DocumentSession* d = window ? windows_.key(window, nullptr) : nullptr;
    if (d) {
      event->ignore();
      // Closing destroys the window: do it after this event has been handled.
      QTimer::singleShot(0, this, [this, d] {
        if (windows_.contains(d)) closeDocument(d);
      });
      return true;
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

bool MainWindow::closeDocument(DocumentSession* document) {
  if (document->isModified() && interactive_) {
    const auto answer = QMessageBox::question(
        this, tr("Close model"),
        tr("%1 has changes that are not saved. Save them before closing?")
            .arg(document->modelName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save && !saveDocument(document)) return false;
  }
  recovery_.discard(*document);
  undoGroup_->removeStack(document->undoStack());
  QMdiSubWindow* window = windows_.take(document);
  workspace_->close(document);
  if (window) {
    window->removeEventFilter(this);
    delete window;
  }
  updateTitles();
  return true;
}

bool MainWindow::saveDocument(DocumentSession* document) {
  // Saving over an OpenSim file would lose what ReconSim reads but does not write
  // back (wrap objects, Thelen's curve parameters): the user chooses where, the
  // SIMM files beside it offered first.
  if (document->jointFile().endsWith(QLatin1String(".osim"), Qt::CaseInsensitive)) {
    const QFileInfo source(document->jointFile());
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Save model as"), source.absolutePath() + "/" + source.completeBaseName() + ".jnt",
        tr("SIMM joint files (*.jnt);;OpenSim models (*.osim)"));
    return !file.isEmpty() && saveDocumentAs(document, file);
  }
  return saveDocumentAs(document, document->jointFile());
}

bool MainWindow::saveDocumentAs(DocumentSession* document, const QString& jointFile) {
  try {
    document->saveAs(jointFile);
  } catch (const std::exception& error) {
    reportError(tr("Could not save %1: %2").arg(jointFile, QString::fromUtf8(error.what())));
    return false;
  }
  recovery_.discard(*document);
  addRecentFile(document->jointFile());
  statusBar()->showMessage(tr("Saved %1").arg(document->jointFile()), 5000);
  updateTitles();
  return true;
}

void MainWindow::autosaveNow() {
  for (const auto& d : workspace_->documents()) {
    if (!d->isModified()) {
      recovery_.discard(*d);
      continue;
    }
    guarded(QStringLiteral("autosave"), [&] { recovery_.autosave(*d); });
  }
}

int MainWindow::offerRecovery(RecoveryPolicy policy) {
  const std::vector<RecoveryEntry> entries = recovery_.pending();
  if (entries.empty()) return 0;
  if (policy == RecoveryPolicy::Ask) {
    QStringList names;
    for (const RecoveryEntry& e : entries) {
      names += QStringLiteral("%1 (%2, autosaved %3)").arg(e.name, e.jointFile, e.savedAt);
    }
    const auto answer = QMessageBox::question(
        this, tr("Restore models"),
        tr("ReconSim did not close normally. Restore the unsaved changes to these models?\n\n%1")
            .arg(names.join('\n')),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    policy = answer == QMessageBox::Yes ? RecoveryPolicy::Restore : RecoveryPolicy::Discard;
  }
  int restored = 0;
  for (const RecoveryEntry& e : entries) {
    if (policy == RecoveryPolicy::Discard) {
      recovery_.remove(e);
      continue;
    }
    try {
      std::unique_ptr<DocumentSession> document = recovery_.restore(e, options_.boneCutter);
      DocumentSession* d = document.get();
      addDocumentWindow(d);
      workspace_->add(std::move(document));
      ++restored;
    } catch (const std::exception& error) {
      reportError(tr("Could not restore %1: %2").arg(e.name, QString::fromUtf8(error.what())));
    }
  }
  updateTitles();
  return restored;
}

void MainWindow::showDocumentsSideBySide() {
  mdi_->setViewMode(QMdiArea::SubWindowView);
  mdi_->tileSubWindows();
}

void MainWindow::updateTitles() {
  for (auto it = windows_.begin(); it != windows_.end(); ++it) {
    it.value()->setWindowTitle(it.key()->modelName() +
                               (it.key()->isModified() ? QStringLiteral(" *") : QString()));
  }
  DocumentSession* d = workspace_->current();
  setWindowTitle(d ? tr("%1%2 - ReconSim").arg(d->modelName(), d->isModified() ? "*" : "")
                   : tr("ReconSim"));
}

void MainWindow::reportError(const QString& message) {
  lastError_ = message;
  statusBar()->showMessage(message, 10000);
  if (interactive_) QMessageBox::warning(this, tr("ReconSim"), message);
}

void MainWindow::addRecentFile(const QString& path) {
  const auto s = settings();
  QStringList files = s->value(kRecentKey).toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  s->setValue(kRecentKey, files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = settings()->value(kRecentKey).toStringList();
  for (const QString& f : files) {
    recentMenu_->addAction(f, this, [this, f] { openModel(f); });
  }
  recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  for (const auto& d : std::vector<DocumentSession*>([this] {
         std::vector<DocumentSession*> v;
         for (const auto& d : workspace_->documents()) v.push_back(d.get());
         return v;
       }())) {
    if (!closeDocument(d)) {
      event->ignore();
      return;
    }
  }
  saveLayout();
  event->accept();
}

void MainWindow::openDialog() {
  const QStringList files = QFileDialog::getOpenFileNames(
      this, tr("Open model (a joint file, and its muscle file if it is elsewhere)"), QString(),
      tr("Models (*.jnt *.msl *.osim);;SIMM models (*.jnt *.msl);;OpenSim models (*.osim);;"
         "All files (*)"));
  QString joint, muscle;
  for (const QString& f : files) {
    if (f.endsWith(QLatin1String(".msl"), Qt::CaseInsensitive)) {
      muscle = f;
    } else {
      joint = f;
    }
  }
  if (joint.isEmpty() && !muscle.isEmpty()) {
    reportError(tr("Choose the model's joint (.jnt) file as well as its muscle file."));
    return;
  }
  if (!joint.isEmpty()) openModel(joint, muscle);
}

void MainWindow::openFolderDialog() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Open model folder"));
  if (!folder.isEmpty()) openModel(folder);
}

void MainWindow::saveCurrent() {
  if (DocumentSession* d = workspace_->current()) saveDocument(d);
}

void MainWindow::saveCurrentAs() {
  DocumentSession* d = workspace_->current();
  if (!d) return;
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Save model as"), d->jointFile(),
                                   tr("SIMM joint files (*.jnt);;OpenSim models (*.osim)"));
  if (!file.isEmpty()) saveDocumentAs(d, file);
}

void MainWindow::exportProcedure() {
  DocumentSession* d = workspace_->current();
  if (!d) return;
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Export procedure as Lua"), d->modelName() + QStringLiteral("_procedure.lua"),
      tr("Lua scripts (*.lua)"));
  if (!file.isEmpty()) exportProcedureTo(file);
}

bool MainWindow::exportProcedureTo(const QString& luaFile) {
  DocumentSession* d = workspace_->current();
  if (!d) return false;
  try {
    // A script that runs on its own: it loads the model the document's edits
    // start from, replays them and saves the result (`reconsim run FILE --out DIR`).
    writeStandaloneProcedure(*d, luaFile);
  } catch (const std::exception& error) {
    reportError(QString::fromUtf8(error.what()));
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1").arg(luaFile), 5000);
  return true;
}

void MainWindow::exportImage() {
  DocumentSession* d = workspace_->current();
  if (!d) return;
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Export image"), d->modelName() + QStringLiteral(".png"), tr("PNG images (*.png)"));
  if (!file.isEmpty()) exportImageTo(file);
}

bool MainWindow::exportImageTo(const QString& pngFile) {
  DocumentSession* d = workspace_->current();
  if (!d) return false;
  try {
    // Off-screen, at print size, whatever the viewer's window is.
    render::RenderOptions options;
    options.width = 1600;
    options.height = 1200;
    const render::RenderResult result = render::render_image(
        d->model(), d->state(), d->modelFolder().toStdString(), options, pngFile.toStdString());
    for (const std::string& w : result.warnings) {
      ProblemLog::instance().report(tr("export image"), QString::fromStdString(w));
    }
  } catch (const std::exception& error) {
    reportError(QString::fromUtf8(error.what()));
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1").arg(pngFile), 5000);
  return true;
}

void MainWindow::runScript() {
  DocumentSession* d = workspace_->current();
  if (!d) return;
  const QString script = QFileDialog::getOpenFileName(this, tr("Run Lua script"), QString(),
                                                      tr("Lua scripts (*.lua)"));
  if (script.isEmpty()) return;
  const QString out = QFileDialog::getExistingDirectory(this, tr("Folder for the script's output"));
  if (out.isEmpty()) return;
  runScriptFile(script, out);
}

bool MainWindow::runScriptFile(const QString& script, const QString& outputFolder) {
  DocumentSession* d = workspace_->current();
  if (!d) {
    reportError(tr("Open a model to run %1 on.").arg(script));
    return false;
  }
  // What it prints goes to the console, opened for it.
  auto* console = consoleDock_->findChild<LuaConsole*>();
  consoleDock_->show();
  consoleDock_->raise();
  console->appendOutput(tr("> run %1").arg(script));
  const DocumentScriptRun result = runScriptFileOnDocument(
      *d, script, outputFolder, [console](const QString& line) { console->appendOutput(line); });
  if (!result.ok) {
    console->appendOutput(result.error);
    reportError(result.error);
    return false;
  }
  statusBar()->showMessage(
      tr("%1 finished: %2 edit(s) of %3; output in %4")
          .arg(QFileInfo(script).fileName())
          .arg(result.operations)
          .arg(d->modelName(), outputFolder),
      10000);
  return true;
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About ReconSim"),
      tr("<b>ReconSim</b> %1<br>Design musculoskeletal surgery on SIMM models: a re-implementation "
         "of Delp's 1990 surgery simulation system.<br>Tool API %2.")
          .arg(QApplication::applicationVersion(), QLatin1String(sdk::kApiVersion)));
}

void MainWindow::showPlugins() {
  PluginsDialog dialog(plugins_, pluginSearchPath(options_.pluginPaths), this);
  dialog.exec();
}

}  // namespace reconsim::gui
