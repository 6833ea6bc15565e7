#include "MotionPlayback.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace reconsim::motion_player {

namespace {

std::vector<ClampedCoordinate> clamped_coordinates(const Model& model, const Motion& motion,
                                                   const ResolvedMapping& mapping) {
  const std::vector<int> counts = clamped_frame_counts(model, motion, mapping);
  std::vector<ClampedCoordinate> clamped;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] > 0) {
      clamped.push_back({model.coordinates[mapping.maps[k].coordinate].name, counts[k]});
    }
  }
  return clamped;
}

}  // namespace

std::string MotionPlayback::defaultMappingText(const Model& model, const Motion& motion) {
  return default_coordinate_mapping_text(model, motion);
}

void MotionPlayback::open(const std::string& path, const Model& model) {
  open(read_motion(path), path, model);
}

void MotionPlayback::open(Motion motion, const std::string& name, const Model& model) {
  if (motion.frame_count() == 0) {
    throw ParseError({name, 0, 0}, "the motion has no frames");
  }
  std::string text = defaultMappingText(model, motion);
  CoordinateMapping mapping = parse_coordinate_mapping(text, kMappingName);
  try {
    bind(motion, name, mapping, text, model);
  } catch (const std::exception& e) {
    unbind(e.what());
    motion_ = std::move(motion);
    name_ = name;
    mapping_ = std::move(mapping);
    mappingText_ = std::move(text);
  }
  time_ = startTime();
}

void MotionPlayback::setMappingText(const std::string& text, const Model& model,
                                    const std::string& name) {
  if (!hasMotion()) throw std::invalid_argument("open a motion first");
  CoordinateMapping mapping = parse_coordinate_mapping(text, name);
  bind(motion_, name_, std::move(mapping), text, model);
}

bool MotionPlayback::rebind(const Model& model) {
  if (!hasMotion()) return true;
  try {
    bind(motion_, name_, mapping_, mappingText_, model);
    return true;
  } catch (const std::exception& e) {
    unbind(e.what());
    return false;
  }
}

void MotionPlayback::unbind(const std::string& reason) {
  bound_ = false;
  bindError_ = reason;
  resolved_ = ResolvedMapping{};
  clamped_.clear();
}

void MotionPlayback::bind(Motion motion, std::string name, CoordinateMapping mapping,
                          std::string text, const Model& model) {
  // Everything that can throw comes first; the members change only after it all worked.
  ResolvedMapping resolved = resolve_mapping(mapping, model, motion);
  std::vector<ClampedCoordinate> clamped = clamped_coordinates(model, motion, resolved);
  motion_ = std::move(motion);
  name_ = std::move(name);
  mapping_ = std::move(mapping);
  mappingText_ = std::move(text);
  resolved_ = std::move(resolved);
  clamped_ = std::move(clamped);
  bound_ = true;
  bindError_.clear();
  time_ = std::clamp(time_, startTime(), endTime());
}

double MotionPlayback::startTime() const {
  return hasMotion() ? motion_.time.front() : 0.0;
}

double MotionPlayback::endTime() const {
  return hasMotion() ? motion_.time.back() : 0.0;
}

void MotionPlayback::seek(double time) {
  if (!std::isfinite(time)) return;
  time_ = std::clamp(time, startTime(), endTime());
}

void MotionPlayback::seekFrame(std::size_t frame) {
  if (!hasMotion()) return;
  time_ = motion_.time[std::min(frame, motion_.frame_count() - 1)];
}

std::size_t MotionPlayback::frame() const {
  return hasMotion() ? motion_frame_at(motion_, time_) : 0;
}

void MotionPlayback::setSpeed(double speed) {
  if (!std::isfinite(speed)) return;
  speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed);
}

bool MotionPlayback::advance(double wallSeconds) {
  if (!hasMotion()) return false;
  const double start = startTime(), end = endTime();
  const double duration = end - start;
  if (!(duration > 0.0)) return false;  // one frame: nothing to play
  const double t = time_ + std::max(0.0, wallSeconds) * speed_;
  if (t <= end) {
    time_ = t;
    return true;
  }
  if (!loop_) {
    time_ = end;
    return false;
  }
  // Past the end by less than a cycle at any sensible tick, but a stalled event loop may
  // have skipped several: wrap by the remainder.
  time_ = start + std::fmod(t - start, duration);
  return true;
}

std::vector<std::pair<int, double>> MotionPlayback::pose(const Model& model,
                                                          const State& current) const {
  std::vector<std::pair<int, double>> values;
  if (!hasMotion() || !bound_) return values;
  State state = current;
  apply_motion_time(model, motion_, resolved_, time_, state);
  values.reserve(resolved_.maps.size());
  for (const ResolvedMap& map : resolved_.maps) {
    values.emplace_back(map.coordinate, state.q[map.coordinate]);
  }
  return values;
}

}  // namespace reconsim::motion_player
