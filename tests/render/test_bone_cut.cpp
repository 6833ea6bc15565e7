// Cutting a bone mesh along a plane (render/BoneCut.h): exact volumes of cut cubes, a
// polygonized sphere against the spherical cap, every bone of the shipped model and
// OpenSim's femur (when ../shared/data has it) cut through the middle, each fragment
// checked closed and manifold by model/MeshFacts.h (which does not use VTK); bad input.
// No display needed: clipping is not rendering (own program, not test_render).
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/TestPaths.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/model/MeshFacts.h"
#include "reconsim/model/Units.h"
#include "reconsim/render/BoneCut.h"

namespace reconsim::render {
namespace {

namespace fs = std::filesystem;

// The box [0, s]^3 + offset as six outward quads.
BoneMesh cube(double side = 1.0, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  BoneMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.push_back(offset + side * Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  }
  mesh.polygons = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                   {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  return mesh;
}

// A sphere of `radius` about the origin: latitude-longitude quads, triangle fans at the
// poles, outward.
BoneMesh sphere(double radius, int rings, int sectors) {
  BoneMesh mesh;
  mesh.vertices.push_back({0, 0, radius});
  for (int r = 1; r < rings; ++r) {
    const double polar = kPi * r / rings;
    for (int s = 0; s < sectors; ++s) {
      const double azimuth = 2 * kPi * s / sectors;
      mesh.vertices.push_back(radius * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                                       std::sin(polar) * std::sin(azimuth),
                                                       std::cos(polar)));
    }
  }
  mesh.vertices.push_back({0, 0, -radius});
  const int south = static_cast<int>(mesh.vertices.size()) - 1;
  auto ring_vertex = [sectors](int r, int s) { return 1 + (r - 1) * sectors + s % sectors; };
  for (int s = 0; s < sectors; ++s) {
    mesh.polygons.push_back({0, ring_vertex(1, s), ring_vertex(1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      mesh.polygons.push_back({ring_vertex(r, s), ring_vertex(r + 1, s), ring_vertex(r + 1, s + 1),
                               ring_vertex(r, s + 1)});
    }
    mesh.polygons.push_back({ring_vertex(rings - 1, s), south, ring_vertex(rings - 1, s + 1)});
  }
  return mesh;
}

// The signed distances of a mesh's vertices from the plane, lowest and highest.
std::pair<double, double> distance_range(const BoneMesh& mesh, const Eigen::Vector3d& point,
                                         const Eigen::Vector3d& normal) {
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -lowest;
  for (const Eigen::Vector3d& vertex : mesh.vertices) {
    const double d = (vertex - point).dot(normal.normalized());
    lowest = std::min(lowest, d);
    highest = std::max(highest, d);
  }
  return {lowest, highest};
}

// Both fragments closed and manifold, on their own sides, with positive volumes adding up
// to the whole within `relative`.
void expect_good_cut(const BoneMesh& whole, const BoneFragments& fragments,
                     const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double relative,
                     const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(find_manifold_problem(fragments.below).value_or("closed, manifold"),
            "closed, manifold");
  EXPECT_EQ(find_manifold_problem(fragments.above).value_or("closed, manifold"),
            "closed, manifold");
  for (const BoneMesh* fragment : {&fragments.below, &fragments.above}) {
    for (const std::vector<int>& polygon : fragment->polygons) {
      ASSERT_EQ(polygon.size(), 3u) << "fragments are triangle meshes";
    }
    EXPECT_TRUE(fragment->normals.empty());
  }
  const double whole_volume = std::abs(enclosed_volume(whole));
  const double below = enclosed_volume(fragments.below);
  const double above = enclosed_volume(fragments.above);
  EXPECT_GT(below, 0.0) << "outward below fragment";
  EXPECT_GT(above, 0.0) << "outward above fragment";
  EXPECT_NEAR(below + above, whole_volume, relative * whole_volume)
      << "below " << below << ", above " << above << ", whole " << whole_volume;
  // A vertex may sit on the plane (the cap), never beyond it.
  const double size = 1e-9 * std::cbrt(whole_volume);
  EXPECT_LE(distance_range(fragments.below, point, normal).second, size);
  EXPECT_GE(distance_range(fragments.above, point, normal).first, -size);
}

TEST(BoneCut, CubeCutInHalfGivesTwoHalves) {
  const BoneMesh box = cube();
  const Eigen::Vector3d point(0.5, 0.5, 0.5), normal(0, 0, 2);  // need not be unit length
  const BoneFragments halves = cut_bone(box, point, normal);
  expect_good_cut(box, halves, point, normal, 1e-12, "cube at z = 0.5");
  EXPECT_NEAR(enclosed_volume(halves.below), 0.5, 1e-12);
  EXPECT_NEAR(enclosed_volume(halves.above), 0.5, 1e-12);
  EXPECT_NEAR(distance_range(halves.below, point, normal).first, -0.5, 1e-12);
  EXPECT_NEAR(distance_range(halves.above, point, normal).second, 0.5, 1e-12);
}

TEST(BoneCut, CutThroughVerticesAndEdgesSplitsTheCubeAlongItsDiagonal) {
  // The plane x = y holds two of the cube's edges and four of its vertices: nothing new
  // has to be made there, and the halves are two prisms of volume 1/2.
  const BoneMesh box = cube();
  const Eigen::Vector3d point(0, 0, 0), normal(1, -1, 0);
  const BoneFragments halves = cut_bone(box, point, normal);
  expect_good_cut(box, halves, point, normal, 1e-12, "cube along x = y");
  EXPECT_NEAR(enclosed_volume(halves.below), 0.5, 1e-12);
  EXPECT_NEAR(enclosed_volume(halves.above), 0.5, 1e-12);
}

TEST(BoneCut, CubeCornerCutOffIsASixth) {
  // The plane x + y + z = 1 cuts the corner tetrahedron of volume 1/6 off the unit cube;
  // a cube far from the origin and inside out (turned outward first) gives the same.
  const Eigen::Vector3d offset(10.0, -20.0, 30.0);
  BoneMesh box = cube(1.0, offset);
  for (std::vector<int>& polygon : box.polygons) std::reverse(polygon.begin(), polygon.end());
  ASSERT_LT(enclosed_volume(box), 0.0);
  const Eigen::Vector3d point = offset + Eigen::Vector3d(1, 0, 0), normal(1, 1, 1);
  const BoneFragments pieces = cut_bone(box, point, normal);
  expect_good_cut(box, pieces, point, normal, 1e-12, "corner of a cube");
  EXPECT_NEAR(enclosed_volume(pieces.below), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(enclosed_volume(pieces.above), 5.0 / 6.0, 1e-12);
}

TEST(BoneCut, OffCentreSphereCutKeepsItsVolumeAndMatchesTheCap) {
  const double radius = 0.05;
  const BoneMesh ball = sphere(radius, 48, 96);
  ASSERT_FALSE(find_manifold_problem(ball));
  // A tilted plane 2 cm from the centre, through a point off its axis.
  const Eigen::Vector3d normal = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  const double offset = 0.02;
  const Eigen::Vector3d point = offset * normal + Eigen::Vector3d(0.01, 0.01, 0.0).cross(normal);
  const BoneFragments pieces = cut_bone(ball, point, normal);
  expect_good_cut(ball, pieces, point, normal, 0.005, "sphere");
  // Better than the 0.5% asked for: a plane cut only adds the cap, once facing each way.
  EXPECT_NEAR(enclosed_volume(pieces.below) + enclosed_volume(pieces.above), enclosed_volume(ball),
              1e-9 * enclosed_volume(ball));
  // Against the true sphere: the cap beyond the plane, pi h^2 (3 r - h) / 3 with h = r - d,
  // within the polygonization's error (the inscribed polyhedron is slightly smaller).
  const double h = radius - offset;
  const double cap = kPi * h * h * (3 * radius - h) / 3;
  const double ball_volume = 4.0 / 3.0 * kPi * radius * radius * radius;
  EXPECT_NEAR(enclosed_volume(pieces.above), cap, 0.01 * cap);
  EXPECT_NEAR(enclosed_volume(pieces.below), ball_volume - cap, 0.01 * (ball_volume - cap));
}

// Cuts a bone through the middle of its bounding box, across its longest extent.
void cut_through_middle(const BoneMesh& bone, const std::string& name) {
  ASSERT_FALSE(bone.polygons.empty()) << name;
  Eigen::Vector3d min = bone.vertices.front(), max = bone.vertices.front();
  for (const Eigen::Vector3d& v : bone.vertices) {
    min = min.cwiseMin(v);
    max = max.cwiseMax(v);
  }
  Eigen::Index longest = 0;
  (max - min).maxCoeff(&longest);
  const Eigen::Vector3d normal = Eigen::Vector3d::Unit(longest);
  const Eigen::Vector3d point = 0.5 * (min + max);
  const BoneFragments pieces = cut_bone(bone, point, normal);
  expect_good_cut(bone, pieces, point, normal, 0.005, name);
}

TEST(BoneCut, EveryShippedBoneCutsIntoTwoClosedFragments) {
  const fs::path bones = fs::path(test::shipped_model_dir()) / "bones";
  int count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(bones)) {
    if (entry.path().extension() != ".asc") continue;
    const std::string name = entry.path().filename().string();
    const BoneMesh bone = read_bone_file(entry.path().string());
    ASSERT_EQ(find_manifold_problem(bone).value_or("closed"), "closed")
        << "the shipped bone " << name << " is not a closed surface";
    cut_through_middle(bone, name);
    ++count;
  }
  EXPECT_GE(count, 9) << "the shipped model has nine bones";
}

BoneMesh read_vtp(const fs::path& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  BoneMesh mesh;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double x[3];
    data->GetPoint(i, x);
    mesh.vertices.emplace_back(x[0], x[1], x[2]);
  }
  vtkNew<vtkIdList> cell;
  vtkCellArray* polys = data->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(cell)) {
    std::vector<int> polygon;
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k) {
      polygon.push_back(static_cast<int>(cell->GetId(k)));
    }
    mesh.polygons.push_back(polygon);
  }
  return mesh;
}

TEST(BoneCut, OpenSimFemurCutsIntoTwoClosedFragments) {
  // gait2392's femur, a closed remesh (see SOURCE-AND-LICENSE.md beside it).
  const fs::path path = fs::path(test::shared_data_dir()) / "opensim-geometry" / "femur_r.vtp";
  if (!fs::exists(path)) GTEST_SKIP() << "OpenSim's femur is not at " << path;
  const BoneMesh femur = read_vtp(path);
  ASSERT_GT(femur.polygons.size(), 100u);
  ASSERT_EQ(find_manifold_problem(femur).value_or("closed"), "closed");
  cut_through_middle(femur, "femur_r.vtp");
  // An oblique cut across the neck, as a varus osteotomy would make: 6 cm below the top,
  // tilted 30 degrees in the frontal plane.
  Eigen::Vector3d min = femur.vertices.front(), max = min;
  for (const Eigen::Vector3d& v : femur.vertices) {
    min = min.cwiseMin(v);
    max = max.cwiseMax(v);
  }
  const Eigen::Vector3d point(0.5 * (min.x() + max.x()), max.y() - 0.06, 0.5 * (min.z() + max.z()));
  const Eigen::Vector3d normal(0.0, std::cos(30 * kPi / 180), std::sin(30 * kPi / 180));
  expect_good_cut(femur, cut_bone(femur, point, normal), point, normal, 0.005, "femoral neck");
}

TEST(BoneCut, OpenSurfaceIsRefusedNamingTheOpenEdge) {
  // Delp's femur as OpenSim ships it has 265 triangles: an odd count cannot be closed.
  const fs::path path = fs::path(test::shared_data_dir()) / "opensim-geometry" / "r_femur.vtp";
  BoneMesh open = cube();
  open.polygons.pop_back();
  try {
    cut_bone(open, {0.5, 0.5, 0.5}, {0, 0, 1});
    FAIL() << "an open box was cut";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("not a closed surface"), std::string::npos) << message;
    EXPECT_NE(message.find("edge (4, 6) is in 1 polygon"), std::string::npos) << message;
  }
  if (!fs::exists(path)) GTEST_SKIP() << "OpenSim's Delp femur is not at " << path;
  const BoneMesh femur = read_vtp(path);
  ASSERT_EQ(femur.polygons.size() % 2, 1u);
  EXPECT_THROW(cut_bone(femur, {0, -0.2, 0}, {0, 1, 0}), std::invalid_argument);
}

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

std::string error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no std::invalid_argument)";
}

// The std::invalid_argument a cut of `mesh` throws.
std::string cut_error(const BoneMesh& mesh, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& normal) {
  return error_of([&] { cut_bone(mesh, point, normal); });
}

TEST(BoneCut, BadInputIsRefusedWithAReason) {
  const BoneMesh box = cube();
  const Eigen::Vector3d middle(0.5, 0.5, 0.5), up(0, 0, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(contains(cut_error(box, middle, Eigen::Vector3d::Zero()), "normal is zero"));
  EXPECT_TRUE(contains(cut_error(box, middle, {0, nan, 1}), "normal is not finite"));
  EXPECT_TRUE(contains(cut_error(box, {nan, 0, 0}, up), "point is not finite"));
  EXPECT_TRUE(contains(cut_error(BoneMesh{}, middle, up), "no polygons"));
  BoneMesh bad_index = box;
  bad_index.polygons[2][0] = 42;
  EXPECT_TRUE(contains(cut_error(bad_index, middle, up), "uses vertex 42"));
  // Planes that miss: the message says where the bone is.
  EXPECT_TRUE(contains(cut_error(box, {0, 0, 2}, up), "misses the bone"));
  EXPECT_TRUE(contains(cut_error(box, {0, 0, 2}, up), "lies below it"));
  EXPECT_TRUE(contains(cut_error(box, {0, 0, -1}, up), "lies above it"));
  // Touching a face only is a miss too: one side would be empty.
  EXPECT_TRUE(contains(cut_error(box, {0, 0, 1}, up), "misses the bone"));
}

TEST(BoneCut, SegmentBonesSplitOrGoWholeToTheirSide) {
  // A segment of three bones: a cube the plane crosses, one wholly above it (an open box:
  // uncut bones need not be closed), and an empty mesh.
  BoneMesh open_lid = cube(0.5, {0, 0, 2});
  open_lid.polygons.pop_back();
  const std::vector<BoneMesh> bones = {cube(), open_lid, BoneMesh{}};
  const Eigen::Vector3d point(0, 0, 0.25), normal(0, 0, 1);
  const SegmentFragments parts = cut_bones(bones, point, normal);
  ASSERT_EQ(parts.below.size(), 3u);
  ASSERT_EQ(parts.above.size(), 3u);
  EXPECT_NEAR(enclosed_volume(parts.below[0]), 0.25, 1e-12);
  EXPECT_NEAR(enclosed_volume(parts.above[0]), 0.75, 1e-12);
  EXPECT_FALSE(find_manifold_problem(parts.below[0]));
  EXPECT_FALSE(find_manifold_problem(parts.above[0]));
  EXPECT_EQ(parts.above[1], open_lid);
  EXPECT_TRUE(parts.below[1].polygons.empty());
  EXPECT_TRUE(parts.below[2].polygons.empty());
  EXPECT_TRUE(parts.above[2].polygons.empty());

  // All bones on one side, none at all, and an open bone the plane crosses.
  const auto segment_error = [&](const std::vector<BoneMesh>& meshes, const Eigen::Vector3d& at) {
    return error_of([&] { cut_bones(meshes, at, normal); });
  };
  EXPECT_TRUE(contains(segment_error(bones, {0, 0, 5}), "they all lie below it"));
  EXPECT_TRUE(contains(segment_error({BoneMesh{}}, point), "no bone polygons"));
  EXPECT_TRUE(contains(segment_error({}, point), "no bone polygons"));
  const std::string open = segment_error(bones, {0, 0, 2.25});
  EXPECT_TRUE(contains(open, "bone 1 of the segment"));
  EXPECT_TRUE(contains(open, "not a closed surface"));
  EXPECT_TRUE(contains(error_of([&] { cut_bones(bones, point, {0, 0, 0}); }), "normal is zero"));
}

}  // namespace
}  // namespace reconsim::render
