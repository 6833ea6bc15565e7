// A solid described by an approximate signed distance: negative inside, positive outside,
// roughly the distance to the surface nearby. Built from a few primitives (tapered capsules,
// ellipsoids) joined by smooth unions and carved by smooth subtractions, which is enough to
// model bones as rounded shafts, heads, condyles and processes without any sharp creases.
//
// Only +, -, *, / and sqrt are used, all correctly rounded in IEEE arithmetic, so the same
// shape gives the same numbers on every machine (the bone files are compared byte for byte).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace reconsim {

// A capsule whose radius varies linearly from radius_a at a to radius_b at b (a sphere when
// a == b).
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius_a = 0.0;
  double radius_b = 0.0;
};

// An ellipsoid with semi-axes radii along the columns of axes (orthonormal, in the frame).
struct Ellipsoid {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

// The columns of an orthonormal frame whose first axis points along `first` and whose second
// lies in the plane of `first` and `second_hint` (Gram-Schmidt; sqrt only).
Eigen::Matrix3d frame_from(const Eigen::Vector3d& first, const Eigen::Vector3d& second_hint);

class ImplicitShape {
 public:
  // Each part is joined to the shape built so far; `blend` (metres) is the width of the smooth
  // fillet between them (0 gives a sharp union).
  void add(const Capsule& capsule, double blend);
  void add(const Ellipsoid& ellipsoid, double blend);
  // Removes a part (a socket, a notch) with a rounded edge of width `blend`.
  void subtract(const Capsule& capsule, double blend);
  void subtract(const Ellipsoid& ellipsoid, double blend);

  bool empty() const { return parts_.empty(); }
  double distance(const Eigen::Vector3d& p) const;
  // A box holding the solid: the union of the added parts' boxes, widened by their blends.
  void bounds(Eigen::Vector3d& low, Eigen::Vector3d& high) const;

 private:
  enum class Kind { Capsule, Ellipsoid };
  struct Part {
    Kind kind;
    bool carve;
    double blend;
    Capsule capsule;
    Ellipsoid ellipsoid;
  };
  std::vector<Part> parts_;
};

double distance_to(const Capsule& capsule, const Eigen::Vector3d& p);
double distance_to(const Ellipsoid& ellipsoid, const Eigen::Vector3d& p);

}  // namespace reconsim
