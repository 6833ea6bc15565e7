// Fibers of constant thickness (OpenSim's MuscleFixedWidthPennationModel): the
// parallelogram's height l0M sin(alpha0) stays fixed, so sin(alpha) = height / lM,
// up to a maximum angle, which sets the shortest fiber.
#pragma once

#include <cmath>
#include <limits>

namespace reconsim {

class FixedWidthPennation {
 public:
  FixedWidthPennation(double optimal_fiber_length, double pennation_at_optimal,
                      double maximum_angle)
      : pennated_(pennation_at_optimal > std::numeric_limits<double>::epsilon()),
        height_(optimal_fiber_length * std::sin(pennation_at_optimal)),
        maximum_angle_(maximum_angle),
        sin_maximum_(std::sin(maximum_angle)) {
    if (maximum_angle > 1e-14) {  // the fiber's length at the maximum angle
      const double along = height_ * std::cos(maximum_angle) / std::sin(maximum_angle);
      minimum_fiber_length_ = std::sqrt(height_ * height_ + along * along);
    } else {
      minimum_fiber_length_ = 0.01 * optimal_fiber_length;
    }
    minimum_along_tendon_ = minimum_fiber_length_ * std::cos(maximum_angle);
  }

  bool pennated() const { return pennated_; }
  double height() const { return height_; }
  double minimum_fiber_length() const { return minimum_fiber_length_; }

  // Whether the angle at fiber length lM follows asin(height / lM) (false without
  // pennation and where it is held at the maximum).
  bool follows_fiber(double fiber_length) const {
    return pennated_ && fiber_length > minimum_fiber_length_ &&
           height_ / fiber_length < sin_maximum_;
  }
  // The angle at fiber length lM: the maximum at and below the shortest fiber.
  double angle(double fiber_length) const {
    if (!pennated_) return 0.0;
    return follows_fiber(fiber_length) ? std::asin(height_ / fiber_length) : maximum_angle_;
  }
  // The fiber length that spans `muscle_tendon_length - tendon_length` along the
  // tendon (the shortest fiber where that is shorter than its projection).
  double fiber_length(double muscle_tendon_length, double tendon_length) const {
    const double along = muscle_tendon_length - tendon_length;
    if (along >= minimum_along_tendon_) return std::sqrt(height_ * height_ + along * along);
    return minimum_fiber_length_;
  }

 private:
  bool pennated_;
  double height_;
  double maximum_angle_;
  double sin_maximum_;
  double minimum_fiber_length_ = 0.0;
  double minimum_along_tendon_ = 0.0;
};

}  // namespace reconsim
