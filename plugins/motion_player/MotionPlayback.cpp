#include "MotionPlayback.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace reconsim::motion_player {

namespace {

// What the identity rule says, as a mapping text: no entries, so every column named like a
// coordinate drives it.
const char* const kIdentityText =
    "# The motion's columns are named like the model's coordinates: each drives its\n"
    "# coordinate as is (identity by name). Add 'COLUMN -> COORDINATE [scale S] [offset D]'\n"
    "# lines to map other columns, 'COLUMN -> ignore' to leave one out.\n";

std::vector<ClampedCoordinate> clamped_coordinates(const Model& model, const Motion& motion,
                                                   const ResolvedMapping& mapping) {
  std::vector<ClampedCoordinate> clamped;
  for (const ResolvedMap& map : mapping.maps) {
    int frames = 0;
    for (std::size_t f = 0; f < motion.frame_count(); ++f) {
      if (mapping.coordinate_value(model, motion, map, f) != map.unclamped(motion, f)) ++frames;
    }
    if (frames > 0) clamped.push_back({model.coordinates[map.coordinate].name, frames});
  }
  return clamped;
}

}  // namespace

std::string MotionPlayback::defaultMappingText(const Model& model, const Motion& motion) {
  for (const std::string& column : motion.names) {
    if (model.find_coordinate(column) >= 0) return kIdentityText;
  }
  return opensim_gait_to_lower_limb_1990_text();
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
  if (!hasMotion()) return 0;
  const auto after = std::upper_bound(motion_.time.begin(), motion_.time.end(), time_);
  return after == motion_.time.begin() ? 0
                                       : static_cast<std::size_t>(after - motion_.time.begin()) - 1;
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
