#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace reconsim {

// One summand of a degree of freedom: a constant, or a kinematic function of a
// generalized coordinate (Appendix B: "tx 2 constant 1.0 function f2(gencoord)").
struct DofTerm {
  enum class Kind { Constant, Function };
  Kind kind = Kind::Constant;
  double constant = 0.0;  // SI (metres or radians); only for Kind::Constant
  int function = -1;      // index into Model::functions; only for Kind::Function
  int coordinate = -1;    // index into Model::coordinates; only for Kind::Function

  static DofTerm make_constant(double value) { return {Kind::Constant, value, -1, -1}; }
  static DofTerm make_function(int function, int coordinate) {
    return {Kind::Function, 0.0, function, coordinate};
  }
  bool operator==(const DofTerm& o) const {
    return kind == o.kind && constant == o.constant && function == o.function &&
           coordinate == o.coordinate;
  }
};

// A translation component or a rotation angle: the sum of its terms.
struct Dof {
  std::vector<DofTerm> terms;
  bool operator==(const Dof& o) const { return terms == o.terms; }
};

// The steps of a joint's `order`, applied in sequence from the parent frame.
enum class JointStep { Translation, Rotation1, Rotation2, Rotation3 };

// Index of each degree of freedom in Joint::dofs.
enum DofIndex { kTx = 0, kTy, kTz, kR1, kR2, kR3, kDofCount };

// The transformation from a parent segment's frame to a child's (section 3.2.2):
// three translations along the parent's axes and three rotations about
// user-defined axes, composed in `order`. Rotations are body-fixed (each axis is
// turned by the rotations before it); a translation acts along the axes as they
// stand at its place in the order.
struct Joint {
  std::string name;
  int parent = -1;  // segment index
  int child = -1;   // segment index
  std::array<JointStep, 4> order{JointStep::Translation, JointStep::Rotation1,
                                 JointStep::Rotation2, JointStep::Rotation3};
  std::array<Eigen::Vector3d, 3> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                      Eigen::Vector3d::UnitZ()};  // unit length
  std::array<Dof, kDofCount> dofs;

  static bool is_rotation(int dof) { return dof >= kR1; }
};

const char* dof_name(int dof);        // "tx" ... "r3"
const char* to_string(JointStep step);  // "t", "r1", "r2", "r3", as in `order`

}  // namespace reconsim
