// The isometric Hill-type muscle-tendon model of section 3.2.4 and Figure 3.2
// (Zajac 1989): fibers at a pennation angle in series with an elastic tendon.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "reconsim/model/Model.h"
#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {

// One muscle's parameters with inheritance resolved (SI units).
struct MuscleTendonParameters {
  double max_force = 0.0;             // F0M, N
  double optimal_fiber_length = 0.0;  // l0M, m
  double tendon_slack_length = 0.0;   // lsT, m
  double pennation_angle = 0.0;       // alpha at l0M, rad
  double activation = 1.0;            // 0..1
  const ScalarFunction* tendon_force_length = nullptr;   // strain -> F/F0M; none: rigid
  const ScalarFunction* active_force_length = nullptr;   // lM/l0M -> F/F0M; none: 0
  const ScalarFunction* passive_force_length = nullptr;  // lM/l0M -> F/F0M; none: 0
  // A model with curves and an equilibrium of its own (Millard 2012, Thelen 2003);
  // none: the Hill model on the three curves above.
  const MuscleModel* model = nullptr;

  static MuscleTendonParameters of(const Model& model, int muscle);
};

// The equilibrium of fibers and tendon at one muscle-tendon length.
struct MuscleTendonEquilibrium {
  double muscle_tendon_length = 0.0;     // lMT, m
  double fiber_length = 0.0;             // lM, m
  double normalized_fiber_length = 0.0;  // lM / l0M
  double pennation_angle = 0.0;          // alpha, rad
  double tendon_length = 0.0;            // lT, m
  double tendon_stretch = 0.0;           // lT - lsT, m
  double tendon_strain = 0.0;            // (lT - lsT) / lsT
  double tendon_force = 0.0;             // FT, N
  double active_fiber_force = 0.0;       // a F0M fA(lM / l0M), along the fibers, N
  double passive_fiber_force = 0.0;      // F0M fP(lM / l0M), along the fibers, N
  bool slack = false;  // lMT is too short for the tendon to carry force
  // A model's fibers held at their shortest, carrying no force (OpenSim's clamped
  // fiber state); the tendon may still pull.
  bool fiber_at_minimum = false;
  int iterations = 0;  // of the solver

  // The parts of the tendon force that the active and the passive fibers carry.
  double active_tendon_force() const { return active_fiber_force * std::cos(pennation_angle); }
  double passive_tendon_force() const { return passive_fiber_force * std::cos(pennation_angle); }
};

// Where the solver starts: the equilibrium fiber length sampled over the
// muscle-tendon length for one muscle's parameters, interpolated by cubic Hermite
// pieces (slopes from the implicit function theorem). It only moves the start of
// the Newton steps: from it about one step reaches the tolerance instead of about
// two and a half from the generic guess (a full pose in under 10 us). The samples are
// solved when first needed, each on its own (so the table's numbers do not depend
// on the order of use), and kept in the State per muscle: fixed size, so filling
// it allocates nothing; a sweep solves only the few samples its lengths reach.
class EquilibriumGuess {
 public:
  // Whether reset() was last called with these parameters (the same numbers and
  // curves; the peak force only scales forces and is not part of it).
  bool built_for(const MuscleTendonParameters& p) const {
    return p.optimal_fiber_length == l0_ && p.tendon_slack_length == ls_ &&
           p.pennation_angle == alpha0_ && p.activation == activation_ &&
           p.tendon_force_length == curves_[0] && p.active_force_length == curves_[1] &&
           p.passive_force_length == curves_[2] && p.model == model_;
  }
  // Forgets the samples and keeps the parameters they will be solved for.
  void reset(const MuscleTendonParameters& p);
  // reset(), then every sample solved.
  void build(const MuscleTendonParameters& p);

  // The start at muscle-tendon length `lmt` for parameters `p` (those of reset()):
  // the fiber length (m), and where to start looking in the curves (the pieces of
  // the active, passive and tendon curves at the nearest sample's equilibrium, and
  // of the active and passive curves with the tendon just slack). False outside
  // the sampled span (the solver then uses its generic guess).
  struct Start {
    double fiber_length = 0.0;
    std::size_t pieces[3] = {0, 0, 0};
    std::size_t slack_pieces[2] = {0, 0};
  };
  bool start_at(const MuscleTendonParameters& p, double lmt, Start& start);

 private:
  void solve_sample(const MuscleTendonParameters& p, int i);

  // Muscle-tendon lengths from lsT to lsT + kSpan l0M: beyond every length a
  // muscle of the 1990 model reaches (their fibers stay under 2 l0M).
  static constexpr int kNodes = 49;
  static constexpr double kSpan = 3.0;
  double l0_ = 0.0, ls_ = 0.0, alpha0_ = 0.0, activation_ = -1.0;
  const ScalarFunction* curves_[3] = {nullptr, nullptr, nullptr};
  const MuscleModel* model_ = nullptr;
  double step_ = 0.0, inverse_step_ = 0.0;  // metres of lMT between samples
  std::uint64_t solved_ = 0;                // bit i: sample i is solved
  std::array<double, kNodes> fiber_{};      // equilibrium fiber length at each sample, m
  std::array<double, kNodes> slope_{};      // d(lM)/d(lMT) there
  std::array<std::uint16_t, kNodes> pieces_[3]{};        // active, passive, tendon
  std::array<std::uint16_t, kNodes> slack_pieces_[2]{};  // active, passive
};

// A muscle with a model (`parameters.model`) is that model's equilibrium; the rest
// of this comment is the Hill model on the parameters' curves.
// Solves FT = FM cos(alpha) with lMT = lT + lM cos(alpha) and lM sin(alpha) =
// l0M sin(alpha0) (constant thickness). Newton steps on the curves' slopes, as the
// dissertation does, kept inside a bracket that always holds the root, so the
// answer is always finite. Allocates nothing.
// `guess`, when given, must be reset for `parameters` (its samples are solved as
// needed); it changes where the solver starts, and so the last digits of the
// answer (within the tolerance, 1e-10 F0M).
MuscleTendonEquilibrium solve_isometric(const MuscleTendonParameters& parameters,
                                        double muscle_tendon_length,
                                        EquilibriumGuess* guess = nullptr);

}  // namespace reconsim
