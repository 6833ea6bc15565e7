// Finding and reading bone files: the search path's order, OpenSim's names for the
// 1990 model's bones, and every reader.
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkSTLWriter.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <fstream>

#include "reconsim/io/ParseError.h"
#include "reconsim/render/BoneGeometry.h"
#include "reconsim/render/GeometrySearch.h"
#include "render/RenderTestSupport.h"

namespace reconsim::test {
namespace {

namespace fs = std::filesystem;
using render::find_geometry_file;
using render::geometry_search_path;

class GeometrySearch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("reconsim_geometry_search");
    const char* env = std::getenv("RECONSIM_GEOMETRY_PATH");
    if (env) saved_env_ = env;
    had_env_ = env != nullptr;
    unsetenv("RECONSIM_GEOMETRY_PATH");
  }
  void TearDown() override {
    if (had_env_) {
      setenv("RECONSIM_GEOMETRY_PATH", saved_env_.c_str(), 1);
    } else {
      unsetenv("RECONSIM_GEOMETRY_PATH");
    }
    fs::remove_all(dir_);
  }
  void touch(const fs::path& path) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << "x";
  }
  fs::path dir_;
  std::string saved_env_;
  bool had_env_ = false;
};

TEST_F(GeometrySearch, CallerFoldersThenEnvironmentThenTheModelsFolders) {
  setenv("RECONSIM_GEOMETRY_PATH", "/env/a:/env/b", 1);
  const std::vector<std::string> path =
      geometry_search_path("/model", "meshes", {"/mine/1", "/mine/2"});
  const std::vector<std::string> expected{"/mine/1",       "/mine/2", "/env/a",      "/env/b",
                                          "/model/meshes", "/model",  "/model/bones"};
  EXPECT_EQ(path, expected);
}

TEST_F(GeometrySearch, NameAsWrittenWithEachExtension) {
  touch(dir_ / "model/bones/r_femur.stl");
  const auto folders = geometry_search_path((dir_ / "model").string(), "", {});
  EXPECT_EQ(find_geometry_file(folders, "bones/r_femur"),
            (dir_ / "model/bones/r_femur.stl").string());
  EXPECT_EQ(find_geometry_file(folders, "r_femur"), (dir_ / "model/bones/r_femur.stl").string());
  EXPECT_EQ(find_geometry_file(folders, "bones/r_tibia"), "");
}

TEST_F(GeometrySearch, AnExplicitFolderWinsOverTheModelsOwnBones) {
  touch(dir_ / "model/bones/r_tibia.asc");
  touch(dir_ / "opensim/tibia.vtp");
  touch(dir_ / "opensim/tibia_r.vtp");  // mirrored: never taken for the right tibia
  auto folders = geometry_search_path((dir_ / "model").string(), "", {(dir_ / "opensim").string()});
  EXPECT_EQ(find_geometry_file(folders, "bones/r_tibia"), (dir_ / "opensim/tibia.vtp").string());
  // Through the environment variable too.
  setenv("RECONSIM_GEOMETRY_PATH", (dir_ / "opensim").c_str(), 1);
  folders = geometry_search_path((dir_ / "model").string(), "", {});
  EXPECT_EQ(find_geometry_file(folders, "bones/r_tibia"), (dir_ / "opensim/tibia.vtp").string());
  unsetenv("RECONSIM_GEOMETRY_PATH");
  folders = geometry_search_path((dir_ / "model").string(), "", {});
  EXPECT_EQ(find_geometry_file(folders, "bones/r_tibia"),
            (dir_ / "model/bones/r_tibia.asc").string());
}

TEST(OpenSimNames, OfTheDissertationsBones) {
  EXPECT_EQ(render::opensim_geometry_name("bones/sacrum"), "sacrum.vtp");
  EXPECT_EQ(render::opensim_geometry_name("bones/r_pelvis"), "pelvis.vtp");
  EXPECT_EQ(render::opensim_geometry_name("r_femur"), "r_femur.vtp");
  EXPECT_EQ(render::opensim_geometry_name("bones/r_tibia.asc"), "tibia.vtp");
  EXPECT_EQ(render::opensim_geometry_name("r_fibula"), "fibula.vtp");
  EXPECT_EQ(render::opensim_geometry_name("r_pat"), "pat.vtp");
  EXPECT_EQ(render::opensim_geometry_name("r_talus"), "talus.vtp");
  EXPECT_EQ(render::opensim_geometry_name("r_foot"), "foot.vtp");
  EXPECT_EQ(render::opensim_geometry_name("r_bofoot"), "bofoot.vtp");
  EXPECT_EQ(render::opensim_geometry_name("l_femur"), "");
}

TEST(OpenSimGeometry, HoldsEveryBoneOfTheDefaultModel) {
  const std::string geometry = shared_data_dir() + "/opensim-geometry";
  if (!fs::is_directory(geometry)) GTEST_SKIP() << "OpenSim geometry not found at " << geometry;
  const auto folders = geometry_search_path("/nonexistent", "", {geometry});
  for (const Segment& segment : render_model().segments) {
    for (const std::string& bone : segment.bone_files) {
      const std::string found = find_geometry_file(folders, bone);
      ASSERT_FALSE(found.empty()) << bone;
      EXPECT_EQ(fs::path(found).parent_path(), fs::path(geometry)) << bone;
      const vtkSmartPointer<vtkPolyData> surface = render::read_geometry(found);
      EXPECT_GT(surface->GetNumberOfPolys(), 50) << found;
      EXPECT_NE(surface->GetPointData()->GetNormals(), nullptr) << found;
    }
  }
}

class BoneReaders : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_dir("reconsim_bone_readers"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BoneReaders, EveryFormatGivesTheSameSphere) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.02);
  sphere->SetThetaResolution(10);
  sphere->SetPhiResolution(8);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  triangles->Update();
  const vtkIdType polygons = triangles->GetOutput()->GetNumberOfPolys();
  const std::string vtp = (dir_ / "s.vtp").string(), stl = (dir_ / "s.stl").string(),
                    obj = (dir_ / "s.obj").string(), ply = (dir_ / "s.ply").string();
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputConnection(triangles->GetOutputPort());
    w->SetFileName(vtp.c_str());
    w->Write();
  }
  {
    vtkNew<vtkSTLWriter> w;
    w->SetInputConnection(triangles->GetOutputPort());
    w->SetFileName(stl.c_str());
    w->Write();
  }
  {
    vtkNew<vtkOBJWriter> w;
    w->SetInputConnection(triangles->GetOutputPort());
    w->SetFileName(obj.c_str());
    w->Write();
  }
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputConnection(triangles->GetOutputPort());
    w->SetFileName(ply.c_str());
    w->Write();
  }
  for (const std::string& path : {vtp, stl, obj, ply}) {
    const vtkSmartPointer<vtkPolyData> surface = render::read_geometry(path);
    EXPECT_EQ(surface->GetNumberOfPolys(), polygons) << path;
    EXPECT_NE(surface->GetPointData()->GetNormals(), nullptr) << path;
    double bounds[6];
    surface->GetBounds(bounds);
    EXPECT_NEAR(bounds[1] - bounds[0], 0.04, 0.002) << path;
  }
}

TEST_F(BoneReaders, SimmAsciiAndNormAscii) {
  const std::string ascii = (dir_ / "tri.asc").string();
  std::ofstream(ascii) << "4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 3 2\n3 1 2 4\n3 1 4 3\n3 2 3 4\n";
  vtkSmartPointer<vtkPolyData> surface = render::read_geometry(ascii);
  EXPECT_EQ(surface->GetNumberOfPolys(), 4);
  EXPECT_NE(surface->GetPointData()->GetNormals(), nullptr);

  const std::string norm = (dir_ / "tri_norm.asc").string();
  std::ofstream(norm) << "NORM_ASCII\n3 1\n0 1 0 1 0 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n"
                         "0 1 0 0 0 1\n3 0 1 2\n";
  surface = render::read_geometry(norm);
  EXPECT_EQ(surface->GetNumberOfPolys(), 1);
  double n[3];
  surface->GetPointData()->GetNormals()->GetTuple(0, n);
  EXPECT_DOUBLE_EQ(n[2], 1.0);  // the file's own normals are kept
}

TEST_F(BoneReaders, ProblemsNameTheFileAndLine) {
  const std::string bad = (dir_ / "bad.asc").string();
  std::ofstream(bad) << "3 1\n0 0 0\n1 0 zero\n0 1 0\n3 1 2 3\n";
  try {
    render::read_geometry(bad);
    FAIL() << "no error";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.where().file, bad);
    EXPECT_EQ(error.where().line, 3);
  }
  const std::string bad_vtp = (dir_ / "bad.vtp").string();
  std::ofstream(bad_vtp) << "<VTKFile type='PolyData'> not really";
  EXPECT_THROW(render::read_geometry(bad_vtp), ParseError);
  EXPECT_THROW(render::read_geometry((dir_ / "missing.stl").string()), ParseError);
  const std::string empty_stl = (dir_ / "empty.stl").string();
  std::ofstream(empty_stl) << "";
  EXPECT_THROW(render::read_geometry(empty_stl), ParseError);
}

}  // namespace
}  // namespace reconsim::test
