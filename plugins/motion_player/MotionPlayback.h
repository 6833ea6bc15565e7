// The motion player's logic, without widgets (Slicer's module logic): a recorded motion
// (io/MotionFile.h), the mapping of its columns onto the model's coordinates
// (io/CoordinateMapping.h) and the play head, whose time gives the pose. The widget owns
// the clock and the session; this class owns the numbers, so it is tested without a window.
//
// Every change is all or nothing: a motion or a mapping that does not read or does not
// bind to the model throws (ParseError with file:line for what has a line) and leaves the
// playback as it was.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim::motion_player {

// One coordinate the mapping clamps to its range somewhere along the motion.
struct ClampedCoordinate {
  std::string coordinate;
  int frames = 0;  // how many of the motion's frames are outside the range
};

class MotionPlayback {
 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 4.0;

  // The mapping a motion starts with, as the text the user edits: the one rule of every
  // player (default_coordinate_mapping_text, io/CoordinateMapping.h).
  static std::string defaultMappingText(const Model& model, const Motion& motion);
  // The name errors in a typed mapping are reported under ("mapping:LINE:COL: ...").
  static constexpr const char* kMappingName = "mapping";

  // Reads the motion at `path` and binds the default mapping to `model`; the play head
  // goes to the motion's first frame. Throws ParseError (file:line:col) for a motion that
  // does not read, and then nothing changes. A default mapping that does not bind (a
  // motion of some other model) does not throw: the motion is kept unbound, with the
  // reason in bindError(), for the user to edit the mapping.
  void open(const std::string& path, const Model& model);
  // The same for a motion already read (`name` names it in messages).
  void open(Motion motion, const std::string& name, const Model& model);
  // Parses and binds a mapping typed by the user (`name` names it in errors). Throws
  // ParseError ("mapping:LINE:COL: ...") or std::invalid_argument (nothing driven); the
  // previous mapping stays.
  void setMappingText(const std::string& text, const Model& model,
                      const std::string& name = kMappingName);
  // Binds the current mapping again to a changed model (another document, new ranges).
  // False when it no longer binds: the motion is then kept unbound (it drives nothing,
  // since the old indices may not fit the new model) until a mapping binds again.
  bool rebind(const Model& model);

  bool hasMotion() const { return !motion_.time.empty(); }
  // Whether the mapping is bound to the model, and why not (the error's text) when not.
  bool bound() const { return bound_; }
  const std::string& bindError() const { return bindError_; }
  const Motion& motion() const { return motion_; }
  const std::string& motionName() const { return name_; }
  const std::string& mappingText() const { return mappingText_; }
  const ResolvedMapping& resolved() const { return resolved_; }
  // The coordinates the mapping clamps somewhere, with their frame counts (computed when
  // the motion or mapping is bound, so they are reported once, not on every frame).
  const std::vector<ClampedCoordinate>& clamped() const { return clamped_; }

  // The play head, in the motion's seconds, always within [startTime, endTime].
  double time() const { return time_; }
  double startTime() const;
  double endTime() const;
  void seek(double time);
  void seekFrame(std::size_t frame);
  // The frame at or before the play head (0-based).
  std::size_t frame() const;

  double speed() const { return speed_; }
  void setSpeed(double speed);  // clamped to [kMinSpeed, kMaxSpeed]
  bool loop() const { return loop_; }
  void setLoop(bool loop) { loop_ = loop; }

  // Moves the play head by `wallSeconds` of wall-clock time times the speed. At the end
  // it wraps to the start when looping; otherwise it stops on the last frame and returns
  // false (the player pauses).
  bool advance(double wallSeconds);

  // The driven coordinates' values at the play head: (coordinate index, SI value),
  // interpolated between frames and clamped (apply_motion_time). `current` is the
  // session's pose; the coordinates the motion does not drive keep theirs. Empty when
  // there is no motion or it is unbound.
  std::vector<std::pair<int, double>> pose(const Model& model, const State& current) const;

 private:
  void bind(Motion motion, std::string name, CoordinateMapping mapping, std::string text,
            const Model& model);
  void unbind(const std::string& reason);

  Motion motion_;
  std::string name_;
  CoordinateMapping mapping_;
  std::string mappingText_;
  ResolvedMapping resolved_;
  std::vector<ClampedCoordinate> clamped_;
  bool bound_ = false;
  std::string bindError_;
  double time_ = 0.0;
  double speed_ = 1.0;
  bool loop_ = true;
};

}  // namespace reconsim::motion_player
