// The plot maker's window: the menus (PlotSpecPanel), the chart (PlotChartView)
// with a readout of the curves under the pointer, snapshots, and export.
//
// The live curves follow the session: an edit (modelChanged) or a pose change
// (poseChanged: the other coordinates' values are part of the plot) recomputes
// them. A burst of such signals (a slider drag between two frames) is coalesced
// by a 0 ms single-shot timer into one Plot::update, one PlotChart::set_data and
// one render. Moving only the plotted coordinate changes no curve: it moves the
// cursor alone.
#pragma once

#include <QPointF>
#include <QString>
#include <QTimer>
#include <QVariantList>
#include <QWidget>
#include <optional>
#include <vector>

#include "reconsim/plot/PlotData.h"

class QLabel;
class QLayout;
class QLineEdit;
class QToolButton;

namespace reconsim::sdk {
class ModelSession;
struct ModelChange;
}  // namespace reconsim::sdk

namespace reconsim::plot_maker {

class PlotChartView;
class PlotSpecPanel;

class PlotMakerWidget : public QWidget {
  Q_OBJECT
  // How many times the live curves were computed (Plot::update calls).
  Q_PROPERTY(int computeCount READ computeCount)

 public:
  explicit PlotMakerWidget(sdk::ModelSession* session, QWidget* parent = nullptr);
  ~PlotMakerWidget() override;

  const PlotData& data() const { return plot_.data(); }
  int computeCount() const { return computeCount_; }

  // For tests and for callers that know this widget only by its meta-object:
  // the chart's curves as [{label, x: [..], y: [..], snapshot}] (x in display units,
  // y SI), after any pending update.
  Q_INVOKABLE QVariantList curves();
  // How many lines the chart itself holds.
  Q_INVOKABLE int chartCurveCount() const;
  // The cursor (the pose's value of the plotted coordinate, display units), or NaN
  // when there is none or it is outside the plotted range.
  Q_INVOKABLE double cursorX() const;
  // What the readout shows: x, then each curve's y there (NaN where a curve does
  // not reach x).
  Q_INVOKABLE QVariantList readoutValues() const;
  // Where x is drawn in the chart widget (objectName "chart"), or (-1, -1).
  Q_INVOKABLE QPointF chartPosition(double x) const;
  // Runs a pending update now.
  Q_INVOKABLE void updateNow();
  // Copies the live curves as snapshots "LABEL (name)"; false when there are none.
  Q_INVOKABLE bool takeSnapshot(const QString& name);
  Q_INVOKABLE void clearSnapshots();
  // Writes the plot to `path`, the format by its extension (.png .svg .pdf .csv);
  // false and message() when it cannot.
  Q_INVOKABLE bool exportTo(const QString& path);
  // The messages shown under the chart (left-out muscles, a plot that cannot be made).
  Q_INVOKABLE QString message() const;

 signals:
  // After every redraw of the chart.
  void plotUpdated();

 private:
  // The constructor's parts, left to right and top to bottom.
  QWidget* buildSpecPanel(QWidget* splitter);
  QWidget* buildChartColumn(QWidget* splitter);
  QLayout* buildSnapshotBar(QWidget* column);
  QToolButton* buildExportButton(QWidget* column);
  void connectPanelAndChart();
  void connectSession();

  void onModelChanged(const sdk::ModelChange& change);
  void rebuildChoices();
  void schedule(bool recompute);
  void refresh();
  void showReadout();
  void showMessage();
  void exportWithDialog(const QString& extension, const QString& filter);
  std::optional<double> poseValueOfPlottedCoordinate() const;
  bool onlyPlottedCoordinateMoved() const;

  sdk::ModelSession* session_;
  PlotSpecPanel* panel_;
  PlotChartView* chartView_;
  QLabel* readout_;
  QLabel* message_;
  QLineEdit* snapshotName_;
  Plot plot_;
  QTimer refreshTimer_;
  bool specChanged_ = true;
  bool modelEdited_ = true;
  std::vector<double> computedPose_;  // the pose the live curves were computed at
  std::optional<double> cursor_;
  std::optional<double> hoverX_;
  QString notice_;  // from the last rebuild of the menus
  QString error_;   // why the last plot could not be made
  QString exportFolder_;
  int computeCount_ = 0;
};

}  // namespace reconsim::plot_maker
