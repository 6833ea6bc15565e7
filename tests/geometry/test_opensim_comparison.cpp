// The surrogate bones against OpenSim's (../shared/data/opensim-geometry, same segment frames):
// they should occupy about the same place. Skipped when that data is absent.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

#include "MeshMeasures.h"
#include "SurrogateFixture.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

BoneMesh read_vtp(const std::string& path) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  BoneMesh mesh;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double x[3];
    data->GetPoint(i, x);
    mesh.vertices.emplace_back(x[0], x[1], x[2]);
  }
  auto cell = vtkSmartPointer<vtkIdList>::New();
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

TEST(SurrogateBones, SitWhereOpenSimsBonesAre) {
  const fs::path dir = fs::path(test::shared_data_dir()) / "opensim-geometry";
  if (!fs::is_directory(dir)) {
    GTEST_SKIP() << "OpenSim's bone geometry is not at " << dir
                 << " (only needed for this comparison)";
  }
  // OpenSim's file for each surrogate. The solid centroids must be within 2 cm and the
  // bounding boxes must share at least half of their union (an ellipsoid-built stand-in does
  // not fill the box corners of a real bone the same way; half still needs every box to be at
  // the right place with about the right size on all three axes).
  const std::pair<const char*, const char*> pairs[] = {
      {"sacrum", "sacrum.vtp"}, {"r_pelvis", "pelvis.vtp"}, {"r_femur", "r_femur.vtp"},
      {"r_tibia", "tibia.vtp"}, {"r_fibula", "fibula.vtp"}, {"r_pat", "pat.vtp"},
      {"r_talus", "talus.vtp"}, {"r_foot", "foot.vtp"},     {"r_bofoot", "bofoot.vtp"},
  };
  for (const auto& [name, file] : pairs) {
    const fs::path path = dir / file;
    if (!fs::exists(path)) {
      std::cout << "  " << file << " absent, " << name << " not compared\n";
      continue;
    }
    const BoneMesh opensim = read_vtp(path.string());
    ASSERT_FALSE(opensim.vertices.empty()) << path;
    const BoneMesh& ours = test::surrogate(name).mesh;
    const double overlap = test::box_overlap(test::bounding_box(ours), test::bounding_box(opensim));
    const double apart = (test::solid_centroid(ours) - test::solid_centroid(opensim)).norm();
    EXPECT_GE(overlap, 0.5) << name;
    EXPECT_LE(apart, 0.02) << name;
    const Eigen::Vector3d a = test::bounding_box(ours).size();
    const Eigen::Vector3d b = test::bounding_box(opensim).size();
    std::cout << "  " << name << " vs " << file << ": box overlap " << overlap << ", centroids "
              << apart * 1000 << " mm apart, size " << a.transpose() * 100 << " cm vs "
              << b.transpose() * 100 << " cm, centroid "
              << test::solid_centroid(ours).transpose() * 100 << " cm vs "
              << test::solid_centroid(opensim).transpose() * 100 << " cm\n";
  }
}

}  // namespace
}  // namespace reconsim
