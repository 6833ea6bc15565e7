// Property tests of undo, redo and replay: random sequences of random
// valid operations on the shipped model with wrap surfaces (SurgeryFixture.h). Undoing everything gives back exactly the
// original model; redoing everything gives exactly the model after the sequence;
// re-applying the recorded operations to a fresh session reproduces it exactly.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "reconsim/model/Units.h"
#include "surgery/SurgeryFixture.h"

namespace reconsim {
namespace {

using test::model_differences;
using test::shipped_model_with_wraps;

class RandomOperations {
 public:
  explicit RandomOperations(std::uint32_t seed) : rng_(seed) {}

  // A random operation for `model`; it may still be invalid (then apply rejects it).
  Operation next(const Model& model) {
    const Muscle& muscle = pick(model.muscles);
    const int n = static_cast<int>(muscle.points.size());
    switch (integer(0, 26)) {
      case 0: {
        const auto p = static_cast<MuscleParameter>(integer(0, kMuscleParameterCount - 1));
        double v = 0;
        switch (p) {
          case MuscleParameter::MaxForce: v = real(100, 5000); break;
          case MuscleParameter::OptimalFiberLength:
          case MuscleParameter::TendonSlackLength: v = real(0.01, 0.5); break;
          case MuscleParameter::PennationAngle: v = degrees_to_radians(real(0, 89)); break;
          case MuscleParameter::Activation: v = real(0, 1); break;
          case MuscleParameter::MaxContractionVelocity: v = real(1, 20); break;
        }
        return SetMuscleParameter{muscle.name, p, v};
      }
      case 1:
        return coin() ? Operation{ChangeTendonLength{muscle.name, real(-0.05, 0.05)}}
                      : Operation{ChangeTendonLength{muscle.name, real(-20, 20), LengthUnit::Percent}};
      case 2:
        return coin() ? Operation{ChangeFiberLength{muscle.name, real(-0.01, 0.01)}}
                      : Operation{ChangeFiberLength{muscle.name, real(-20, 20), LengthUnit::Percent}};
      case 3: return Tenotomy{muscle.name, !muscle.tenotomized};
      case 4: return AddPathPoint{muscle.name, integer(0, n), pick(model.segments).name, point()};
      case 5: return MovePathPoint{muscle.name, integer(0, n - 1), point()};
      case 6: return DeletePathPoint{muscle.name, integer(0, n - 1)};
      case 7: return SetPointSegment{muscle.name, integer(0, n - 1), pick(model.segments).name};
      case 8: {
        const Coordinate& c = pick(model.coordinates);
        double a = real(-1, 1), b = real(-1, 1);
        if (c.kind == CoordinateKind::Rotational) {
          a = degrees_to_radians(real(-180, 180));
          b = degrees_to_radians(real(-180, 180));
        }
        return SetPointRange{muscle.name, integer(1, std::max(1, n - 2)), c.name, std::min(a, b),
                             std::max(a, b)};
      }
      case 9: {
        const int i = integer(0, n - 1);
        const auto& ranges = muscle.points[i].ranges;
        if (ranges.empty() || coin()) return ClearPointRange{muscle.name, i, ""};
        return ClearPointRange{muscle.name, i, model.coordinates[ranges[0].coordinate].name};
      }
      case 10: {
        TendonTransfer t{muscle.name, pick(model.segments).name, {}, {}};
        if (coin()) {
          t.positions.push_back(point());
        } else {
          for (int i = 0; i < n; ++i) {
            if (coin()) {
              t.points.push_back(i);
              t.positions.push_back(point());
            }
          }
          if (t.points.empty()) t.positions.push_back(point());
        }
        return t;
      }
      case 11: return RestoreMuscle{muscle.name};
      case 12: {
        const KinematicFunction& f = pick(model.functions);
        const int k = integer(0, static_cast<int>(f.curve.size()) - 1);
        const auto& x = f.curve.x();
        double lo = k > 0 ? x[k - 1] : x[k] - 0.1;
        double hi = k + 1 < static_cast<int>(x.size()) ? x[k + 1] : x[k] + 0.1;
        return MoveFunctionPoint{f.name, k, real(lo, hi), f.curve.y()[k] + real(-0.01, 0.01)};
      }
      case 13: {
        const KinematicFunction& f = pick(model.functions);
        const auto& x = f.curve.x();
        return AddFunctionPoint{f.name, real(x.front() - 0.5, x.back() + 0.5), real(-0.1, 0.1)};
      }
      case 14: {
        const KinematicFunction& f = pick(model.functions);
        return DeleteFunctionPoint{f.name, integer(0, static_cast<int>(f.curve.size()) - 1)};
      }
      case 15: {
        const Joint& j = pick(model.joints);
        const int dof = integer(0, kDofCount - 1);
        const double v = Joint::is_rotation(dof) ? degrees_to_radians(real(-30, 30))
                                                 : real(-0.1, 0.1);
        return SetJointConstant{j.name, dof, 0, v};  // rejected when term 0 is a function
      }
      case 16: {
        const Coordinate& c = pick(model.coordinates);
        // A little beyond the range too: a clamped coordinate rejects that.
        const double margin = 0.1 * (c.range_max - c.range_min);
        return SetCoordinate{c.name, real(c.range_min - margin, c.range_max + margin)};
      }
      case 17:
        // Rarely, so that sequences keep muscles to edit.
        if (integer(0, 3) == 0) return RemoveMuscle{muscle.name};
        return SetCoordinate{pick(model.coordinates).name, 0.0};
      case 18: return RestoreJoint{pick(model.joints).name};
      case 19: {
        // A plane roughly across the segment's long axis (y), so that some cuts are
        // valid (many are refused: joints on both sides, names taken).
        Osteotomy o;
        o.segment = pick(model.segments).name;
        o.point = {real(-0.05, 0.05), real(-0.45, 0.05), real(-0.05, 0.05)};
        o.normal = {real(-0.3, 0.3), 1.0, real(-0.3, 0.3)};
        o.moving = coin() ? Osteotomy::Moving::Distal : Osteotomy::Moving::Proximal;
        o.translation = point() * 0.05;
        o.axis = point();
        o.angle = degrees_to_radians(real(-30, 30));
        o.pivot = point();
        if (coin()) o.new_segment = o.segment + "_cut" + std::to_string(integer(0, 2));
        return o;
      }
      case 20: return SetJointAxis{pick(model.joints).name, integer(0, 2), point()};
      case 21: {
        const WrapMethod methods[] = {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial};
        return AddMuscleWrap{muscle.name, pick(model.wrap_objects).name, methods[integer(0, 2)],
                             integer(-1, n), integer(-1, n),
                             integer(0, static_cast<int>(muscle.wraps.size()))};
      }
      case 22:
        if (muscle.wraps.empty() || coin()) {
          return RemoveMuscleWrap{muscle.name, pick(model.wrap_objects).name};
        }
        return RemoveMuscleWrap{muscle.name, model.wrap_objects[pick(muscle.wraps).object].name};
      case 23: {
        const WrapObject& o = pick(model.wrap_objects);
        SetWrapSize size;
        size.object = o.name;
        // Now and then a size of zero, which is refused.
        auto length = [&] { return integer(0, 9) == 0 ? 0.0 : real(0.005, 0.1); };
        switch (o.shape) {
          case WrapShape::Sphere: size.radius = length(); break;
          case WrapShape::Cylinder:
            if (coin()) size.radius = length();
            if (coin() || !size.radius) size.length = length();
            break;
          case WrapShape::Ellipsoid: size.dimensions = Eigen::Vector3d(length(), length(), length()); break;
          case WrapShape::Torus:
            size.inner_radius = length();
            if (coin()) size.outer_radius = length();
            break;
        }
        return size;
      }
      case 24: {
        SetWrapPlacement place;
        place.object = pick(model.wrap_objects).name;
        if (coin()) place.segment = pick(model.segments).name;
        if (coin()) place.translation = point() * 0.1;
        if (coin() || (!place.segment && !place.translation)) {
          place.rotation = Eigen::Vector3d(real(-1, 1), real(-1, 1), real(-1, 1));
        }
        return place;
      }
      case 25: {
        const char* quadrants[] = {"all", "x", "-x", "+y", "-Y", "z", "-z", "none", "w"};
        return SetWrapQuadrant{pick(model.wrap_objects).name, quadrants[integer(0, 8)]};
      }
      default: {
        const WrapObject& o = pick(model.wrap_objects);
        return SetWrapActive{o.name, !o.active};
      }
    }
  }

  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  bool coin() { return integer(0, 1) == 1; }

 private:
  template <class T>
  const T& pick(const std::vector<T>& items) {
    return items[integer(0, static_cast<int>(items.size()) - 1)];
  }
  Eigen::Vector3d point() { return {real(-0.3, 0.3), real(-0.5, 0.5), real(-0.1, 0.1)}; }

  std::mt19937 rng_;
};

// Applies `count` valid random operations; a rejected one must leave the model as it
// was, and another is drawn. Returns the model after each applied operation.
std::vector<Model> apply_random(SurgerySession& session, RandomOperations& random, int count) {
  std::vector<Model> after;
  const Model before = session.model();
  while (static_cast<int>(after.size()) < count) {
    const Operation op = random.next(session.model());
    try {
      session.apply(op);
    } catch (const std::invalid_argument&) {
      const Model& expected = after.empty() ? before : after.back();
      EXPECT_TRUE(model_differences(session.model(), expected).empty())
          << "a rejected " << to_lua(session.model(), op) << " changed the model";
      continue;
    }
    after.push_back(session.model());
  }
  return after;
}

std::string first_difference(const Model& a, const Model& b) {
  const auto d = model_differences(a, b);
  return d.empty() ? std::string() : d.front();
}

TEST(UndoProperties, ThousandRandomSequencesUndoRedoAndReplayExactly) {
  const Model& original = shipped_model_with_wraps();
  RandomOperations random(20261213);
  int operations = 0;
  for (int sequence = 0; sequence < 1000; ++sequence) {
    SurgerySession session(original);
    const int count = random.integer(1, 8);
    const std::vector<Model> after = apply_random(session, random, count);
    operations += count;
    const Model final_model = session.model();
    const std::vector<Operation> recorded = session.operations();
    ASSERT_EQ(static_cast<int>(recorded.size()), count);

    // The procedure: a header and one line per operation.
    const std::string text = session.procedure();
    ASSERT_EQ(std::count(text.begin(), text.end(), '\n'), count + 1);
    ASSERT_EQ(text.rfind("-- ", 0), 0u);

    // Replay of the recorded operations on a fresh session.
    SurgerySession replay(original);
    for (const Operation& op : recorded) replay.apply(op);
    ASSERT_EQ(first_difference(replay.model(), final_model), "") << "sequence " << sequence;
    ASSERT_EQ(replay.procedure(), text);

    // Undo step by step, back to the original.
    for (int k = count - 1; k >= 0; --k) {
      ASSERT_TRUE(session.can_undo());
      session.undo();
      const Model& expected = k == 0 ? original : after[k - 1];
      ASSERT_EQ(first_difference(session.model(), expected), "")
          << "sequence " << sequence << ", undo to step " << k;
    }
    ASSERT_FALSE(session.can_undo());
    ASSERT_EQ(first_difference(session.model(), original), "") << "sequence " << sequence;
    ASSERT_EQ(session.procedure().find('\n') + 1, session.procedure().size());  // header only

    // Redo step by step, to the model after the sequence.
    for (int k = 0; k < count; ++k) {
      ASSERT_TRUE(session.can_redo());
      session.redo();
      ASSERT_EQ(first_difference(session.model(), after[k]), "")
          << "sequence " << sequence << ", redo step " << k;
    }
    ASSERT_FALSE(session.can_redo());
    ASSERT_EQ(first_difference(session.model(), final_model), "") << "sequence " << sequence;
    ASSERT_EQ(session.procedure(), text);
  }
  EXPECT_GT(operations, 4000);
}

TEST(UndoProperties, PartialUndoThenNewOperationsReplayExactly) {
  const Model& original = shipped_model_with_wraps();
  RandomOperations random(7);
  for (int sequence = 0; sequence < 200; ++sequence) {
    SurgerySession session(original);
    apply_random(session, random, random.integer(2, 6));
    const int undo = random.integer(1, static_cast<int>(session.operations().size()));
    for (int k = 0; k < undo; ++k) session.undo();
    apply_random(session, random, random.integer(1, 3));
    ASSERT_FALSE(session.can_redo());
    SurgerySession replay(original);
    for (const Operation& op : session.operations()) replay.apply(op);
    ASSERT_EQ(first_difference(replay.model(), session.model()), "") << "sequence " << sequence;
    while (session.can_undo()) session.undo();
    ASSERT_EQ(first_difference(session.model(), original), "") << "sequence " << sequence;
  }
}

TEST(UndoProperties, EveryKindOfOperationIsExercised) {
  // The generator reaches every alternative of Operation with valid arguments.
  RandomOperations random(99);
  std::vector<int> applied(std::variant_size_v<Operation>, 0);
  SurgerySession session(shipped_model_with_wraps());
  for (int i = 0; i < 3000; ++i) {
    const Operation op = random.next(session.model());
    try {
      session.apply(op);
      ++applied[op.index()];
    } catch (const std::invalid_argument&) {
    }
  }
  for (std::size_t k = 0; k < applied.size(); ++k) EXPECT_GT(applied[k], 0) << "kind " << k;
  while (session.can_undo()) session.undo();
  EXPECT_EQ(first_difference(session.model(), shipped_model_with_wraps()), "");
}

}  // namespace
}  // namespace reconsim
