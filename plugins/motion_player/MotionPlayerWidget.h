// The motion player (section 7.3's animation sequences): open a .mot or .sto, check or
// edit how its columns map onto the model's coordinates, then play, pause, scrub, set the
// speed and loop. The pose goes through the session (setCoordinate), so the viewer and
// every other tool follow; like the viewer's sliders it is a pose, not an undoable edit.
// The numbers live in MotionPlayback; this widget holds the clock and the controls.
#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "MotionPlayback.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLayout;
class QPlainTextEdit;
class QPushButton;
class QSlider;

namespace reconsim::sdk {
class ModelSession;
struct ModelChange;
}  // namespace reconsim::sdk

namespace reconsim::motion_player {

class MotionPlayerWidget : public QWidget {
  Q_OBJECT

 public:
  explicit MotionPlayerWidget(sdk::ModelSession* session, QWidget* parent = nullptr);

  // Opens a motion with the default mapping and poses the model at its first frame
  // (what the Open button does after its dialog). On an error the status line shows it
  // (file:line) and the previous motion stays; returns whether it opened.
  Q_INVOKABLE bool openMotion(const QString& path);
  // Parses and applies a mapping text as the Apply button does; false (and the error
  // with its line under the text) when it does not bind, the previous mapping kept.
  Q_INVOKABLE bool applyMapping(const QString& text);
  Q_INVOKABLE void play();
  Q_INVOKABLE void pause();
  Q_INVOKABLE bool isPlaying() const { return timer_.isActive(); }
  // The play head: the motion's time in seconds, and the frame at or before it.
  Q_INVOKABLE double currentTime() const { return playback_.time(); }
  Q_INVOKABLE int currentFrame() const { return static_cast<int>(playback_.frame()); }

  const MotionPlayback& playback() const { return playback_; }

 private:
  // The constructor's parts, top to bottom.
  QLayout* buildMotionBar();
  QLayout* buildTransport();
  QLayout* buildPlayOptions();
  QWidget* buildMappingPanel();
  void connectControls();  // the transport, the options and the mapping's buttons
  void connectSession();

  void chooseMotion();  // the file dialog
  void loadMappingFile();
  void tick();
  // Moves the play head by the wall-clock time since the last step and poses the model
  // there; false at the end of a motion that does not loop (or on an error).
  bool step();
  void scrubTo(int frame);
  void onModelChanged(const sdk::ModelChange& change);
  void rebind();
  // Sets the driven coordinates of the session's pose to the play head's values.
  void applyPose();
  void showMotion();  // the controls for a newly opened (or closed) motion
  void showTime();    // the slider and the frame/time label at the play head
  void showStatus();  // what is driven, what is clamped (once per motion and mapping)
  void showError(QLabel* label, const QString& message);
  void showMappingPanel(bool show);

  sdk::ModelSession* session_;
  MotionPlayback playback_;
  QTimer timer_;
  QElapsedTimer clock_;  // wall-clock time since the last tick

  QPushButton* openButton_;
  QLabel* motionLabel_;
  QPushButton* mappingButton_;  // shows and hides the mapping panel
  QPushButton* playButton_;
  QSlider* slider_;
  QLabel* timeLabel_;
  QDoubleSpinBox* speedBox_;
  QCheckBox* loopBox_;
  QWidget* mappingPanel_;
  QPlainTextEdit* mappingEdit_;
  QPushButton* applyMappingButton_;
  QPushButton* defaultMappingButton_;
  QPushButton* loadMappingButton_;
  QLabel* mappingError_;
  QLabel* status_;
};

}  // namespace reconsim::motion_player
