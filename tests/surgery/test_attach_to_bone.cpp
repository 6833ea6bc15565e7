// "Attach to bone" (surgery/AttachToBone.h) on the shipped model's bones, read by
// io/SegmentSurface.h: the point lands on the bone surface, the muscle length
// changes by exactly what the move does to the path, the closest-point tree agrees
// with a search of every triangle on real bones, and bad input is a clear error.
// The shipped bones are in the source tree; the tests skip when they are absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <random>
#include <stdexcept>

#include "reconsim/io/SegmentSurface.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MeshClosestPoint.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/surgery/AttachToBone.h"
#include "surgery/SurgeryFixture.h"

namespace reconsim {
namespace {

using test::shipped_model;

const std::string kModelFolder = RECONSIM_SOURCE_DIR "/resources/models/lower_limb_1990";

std::vector<std::string> shipped_folders() {
  return bone_folders(kModelFolder, shipped_model().bone_path);
}

bool shipped_bones_present() {
  return std::filesystem::is_regular_file(kModelFolder + "/bones/r_tibia.asc");
}

// The distance of p to the surface by a search of every triangle.
double distance_to_surface(const std::vector<BoneMesh>& bones, const Eigen::Vector3d& p) {
  double best = HUGE_VAL;
  for (const BoneMesh& mesh : bones) {
    for (const auto& poly : mesh.polygons) {
      for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
        const Eigen::Vector3d q = closest_point_on_triangle(
            p, mesh.vertices[poly[0]], mesh.vertices[poly[i]], mesh.vertices[poly[i + 1]]);
        best = std::min(best, (p - q).norm());
      }
    }
  }
  return best;
}

// The path length from the points' root-frame positions, independently of the
// model's own length function.
double path_length(const Model& model, int muscle, const State& state) {
  double length = 0.0;
  const Eigen::Vector3d* previous = nullptr;
  Eigen::Vector3d last;
  for (const PathPoint& point : model.muscles[muscle].points) {
    if (!is_point_active(point, state)) continue;
    const Eigen::Vector3d here = point_in_root(point, state);
    if (previous) length += (here - last).norm();
    last = here;
    previous = &last;
  }
  return length;
}

TEST(AttachToBone, ThePointLandsOnItsSegmentsBoneAndTheLengthFollows) {
  if (!shipped_bones_present()) GTEST_SKIP() << "the shipped bones are absent";
  const Model& original = shipped_model();
  std::map<int, std::vector<BoneMesh>> bones_of;  // by segment, read once
  int attached = 0;
  int moved_far = 0;  // more than a tenth of a millimetre: the attach did something
  for (const char* name : {"SOL", "TIBPOST", "GMAX1", "RF", "VASLAT", "TIBANT", "PERLONG"}) {
    const int m = original.find_muscle(name);
    ASSERT_GE(m, 0) << name;
    const int count = static_cast<int>(original.muscles[m].points.size());
    for (int index : {0, count - 1}) {
      SurgerySession session(original);
      const PathPoint& point = original.muscles[m].points[index];
      if (!bones_of.count(point.segment)) {
        bones_of[point.segment] = read_segment_bones(original, point.segment, shipped_folders());
      }
      const std::vector<BoneMesh>& bones = bones_of[point.segment];
      ASSERT_FALSE(bones.empty()) << name;
      const MovePathPoint op = attach_point_to_bone(original, bones, name, index);
      EXPECT_EQ(op.muscle, name);
      EXPECT_EQ(op.index, index);
      EXPECT_LT(distance_to_surface(bones, op.position), 1e-9) << name << " " << index;
      // It moved to the nearest surface point: no vertex is nearer than it.
      const double moved = (op.position - point.position).norm();
      double nearest_vertex = HUGE_VAL;
      for (const BoneMesh& bone : bones) {
        for (const Eigen::Vector3d& v : bone.vertices) {
          nearest_vertex = std::min(nearest_vertex, (v - point.position).norm());
        }
      }
      EXPECT_GE(nearest_vertex, moved - 1e-15) << name << " " << index;

      State before(original);
      update_kinematics(original, before);
      const double length_before = muscle_tendon_length(original, m, before);
      const double path_before = path_length(original, m, before);
      session.apply(op);
      State after(session.model());
      update_kinematics(session.model(), after);
      const double length_after = muscle_tendon_length(session.model(), m, after);
      EXPECT_NEAR(length_after - length_before,
                  path_length(session.model(), m, after) - path_before, 1e-12)
          << name << " " << index;
      // Moving an end point by d changes the length by at most d.
      EXPECT_LE(std::abs(length_after - length_before), moved + 1e-12);
      if (moved > 1e-6) {
        EXPECT_NE(length_after, length_before);
      }
      if (moved > 1e-4) ++moved_far;

      // Attaching again keeps it where it is; undo puts it back.
      const MovePathPoint again = attach_point_to_bone(session.model(), bones, name, index);
      EXPECT_LT((again.position - op.position).norm(), 1e-12);
      session.undo();
      EXPECT_EQ(session.model().muscles[m].points[index].position, point.position);
      ++attached;
    }
  }
  EXPECT_EQ(attached, 14);
  EXPECT_GT(moved_far, 0);
}

TEST(AttachToBone, TheTreeEqualsBruteForceOnTheShippedBones) {
  if (!shipped_bones_present()) GTEST_SKIP() << "the shipped bones are absent";
  const Model& model = shipped_model();
  std::mt19937 rng(11);
  for (const Segment& segment : model.segments) {
    const std::vector<BoneMesh> bones =
        read_segment_bones(model, model.find_segment(segment.name), shipped_folders());
    if (bones.empty()) continue;
    const MeshClosestPoint tree(bones);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL);
    Eigen::Vector3d hi = -lo;
    for (const BoneMesh& b : bones) {
      for (const Eigen::Vector3d& v : b.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
    }
    std::uniform_real_distribution<double> u(-0.2, 1.2);
    for (int i = 0; i < 100; ++i) {
      const Eigen::Vector3d t(u(rng), u(rng), u(rng));
      const Eigen::Vector3d p = lo + t.cwiseProduct(hi - lo);
      const SurfacePoint s = tree.closest(p);
      EXPECT_EQ(s.distance, distance_to_surface(bones, p)) << segment.name;
      const MeshClosestPoint::Triangle& tri = tree.triangle(s.triangle);
      EXPECT_LT((closest_point_on_triangle(s.point, tri.a, tri.b, tri.c) - s.point).norm(), 1e-12);
    }
  }
}

TEST(AttachToBone, BadArgumentsAreClearErrors) {
  const Model& model = shipped_model();
  const std::vector<BoneMesh> none;
  BoneMesh triangle;
  triangle.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.polygons = {{0, 1, 2}};
  auto message = [&](const std::vector<BoneMesh>& bones, const std::string& muscle, int index) {
    try {
      attach_point_to_bone(model, bones, muscle, index);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({triangle}, "NOPE", 0), "unknown muscle 'NOPE'");
  const int n = static_cast<int>(model.muscles[model.find_muscle("SOL")].points.size());
  EXPECT_EQ(message({triangle}, "SOL", n), "muscle SOL has no point " + std::to_string(n + 1) +
                                               " (it has " + std::to_string(n) + ")");
  EXPECT_EQ(message({triangle}, "SOL", -1),
            "muscle SOL has no point 0 (it has " + std::to_string(n) + ")");
  const std::string segment =
      model.segments[model.muscles[model.find_muscle("SOL")].points[0].segment].name;
  EXPECT_EQ(message(none, "SOL", 0), "point 1 of SOL is on segment " + segment +
                                         ", which has no bone surface to attach it to");
  EXPECT_EQ(message({BoneMesh{}}, "SOL", 0), message(none, "SOL", 0));
  // With a surface given, the point goes onto it (here the triangle z = 0).
  const MovePathPoint op = attach_point_to_bone(model, {triangle}, "SOL", 0);
  EXPECT_EQ(op.position.z(), 0.0);
}

TEST(SegmentSurface, FindsAndReadsASegmentsBonesOrSaysWhatIsMissing) {
  const Model& model = shipped_model();
  EXPECT_THROW(read_segment_bones(model, -1, shipped_folders()), std::invalid_argument);
  EXPECT_THROW(
      read_segment_bones(model, static_cast<int>(model.segments.size()), shipped_folders()),
      std::invalid_argument);
  const int tibia = model.find_segment("tibia");
  ASSERT_GE(tibia, 0);
  try {
    read_segment_bones(model, tibia, {"/nonexistent"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "bone file bones/r_tibia of segment tibia was not found (looked in /nonexistent)");
  }
  const std::vector<std::string> folders = bone_folders("/m", "");
  EXPECT_EQ(folders, (std::vector<std::string>{"/m", "/m/bones"}));
  EXPECT_EQ(bone_folders("/m", "geometry"),
            (std::vector<std::string>{"/m/geometry", "/m", "/m/bones"}));
  EXPECT_EQ(bone_folders("/m", "/abs"), (std::vector<std::string>{"/abs", "/m", "/m/bones"}));
  if (!shipped_bones_present()) GTEST_SKIP() << "the shipped bones are absent";
  const std::vector<BoneMesh> bones = read_segment_bones(model, tibia, shipped_folders());
  ASSERT_EQ(bones.size(), 2u);  // r_tibia and r_fibula
  EXPECT_GT(bones[0].polygons.size(), 100u);
  EXPECT_EQ(find_simm_bone_file({kModelFolder + "/bones"}, "r_tibia"),
            kModelFolder + "/bones/r_tibia.asc");
  EXPECT_EQ(find_simm_bone_file({kModelFolder}, "bones/r_tibia"),
            kModelFolder + "/bones/r_tibia.asc");
  EXPECT_EQ(find_simm_bone_file({kModelFolder}, "r_nothing"), "");
}

}  // namespace
}  // namespace reconsim
