#include "reconsim/geometry/Polygonize.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "reconsim/geometry/MeshTopology.h"

namespace reconsim {

namespace {

template <class T>
vtkSmartPointer<T> make() {
  return vtkSmartPointer<T>::New();
}

// Switches VTK's SMP backend to sequential while alive: flying edges and the normals filter
// run in parallel otherwise, and their output order (point ids) would follow the threads.
class SequentialSmp {
 public:
  SequentialSmp() : previous_(vtkSMPTools::GetBackend()) { vtkSMPTools::SetBackend("Sequential"); }
  ~SequentialSmp() { vtkSMPTools::SetBackend(previous_.c_str()); }
  SequentialSmp(const SequentialSmp&) = delete;
  SequentialSmp& operator=(const SequentialSmp&) = delete;

 private:
  std::string previous_;
};

// The double nearest to value rounded to `decimals` decimals: an integer divided by an exact
// power of ten, so it prints as that short decimal.
double rounded(double value, int decimals) {
  double scale = 1.0;
  for (int i = 0; i < decimals; ++i) scale *= 10.0;
  const double r = std::round(value * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // no "-0" in the files
}

vtkSmartPointer<vtkImageData> sample(const ImplicitShape& shape, double h) {
  Eigen::Vector3d low;
  Eigen::Vector3d high;
  shape.bounds(low, high);
  // Two empty voxels on every side, so the zero level closes inside the grid.
  const double margin = 2.0 * h;
  low.array() -= margin;
  high.array() += margin;
  int dims[3];
  for (int axis = 0; axis < 3; ++axis) {
    dims[axis] = static_cast<int>(std::ceil((high[axis] - low[axis]) / h)) + 1;
  }
  auto image = make<vtkImageData>();
  image->SetDimensions(dims);
  image->SetOrigin(low.x(), low.y(), low.z());
  image->SetSpacing(h, h, h);
  auto values = make<vtkDoubleArray>();
  values->SetName("distance");
  values->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        const Eigen::Vector3d p = low + h * Eigen::Vector3d(i, j, k);
        double d = shape.distance(p);
        // Keep the grid clear of the exact level: a node on it gives zero-length edges.
        if (d == 0.0) d = 1e-12;
        values->SetValue(id++, d);
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

BoneMesh to_bone_mesh(vtkPolyData* surface, const SurfaceOptions& options) {
  BoneMesh mesh;
  vtkPoints* points = surface->GetPoints();
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  if (points == nullptr || normals == nullptr) {
    throw std::runtime_error("polygonizing gave no surface");
  }
  mesh.vertices.reserve(static_cast<std::size_t>(points->GetNumberOfPoints()));
  mesh.normals.reserve(mesh.vertices.capacity());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double x[3];
    double n[3];
    points->GetPoint(i, x);
    normals->GetTuple(i, n);
    mesh.vertices.emplace_back(rounded(x[0], options.coordinate_decimals),
                               rounded(x[1], options.coordinate_decimals),
                               rounded(x[2], options.coordinate_decimals));
    mesh.normals.emplace_back(rounded(n[0], options.normal_decimals),
                              rounded(n[1], options.normal_decimals),
                              rounded(n[2], options.normal_decimals));
  }
  vtkCellArray* polys = surface->GetPolys();
  auto cell = make<vtkIdList>();
  polys->InitTraversal();
  while (polys->GetNextCell(cell)) {
    std::vector<int> polygon;
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k) {
      polygon.push_back(static_cast<int>(cell->GetId(k)));
    }
    mesh.polygons.push_back(std::move(polygon));
  }
  return mesh;
}

}  // namespace

BoneMesh polygonize(const ImplicitShape& shape, const SurfaceOptions& options) {
  if (shape.empty()) throw std::invalid_argument("polygonize: the shape has no parts");
  if (!(options.voxel_size > 0.0) || options.target_triangles < 4 ||
      options.coordinate_decimals < 1 || options.coordinate_decimals > 12 ||
      options.normal_decimals < 1 || options.normal_decimals > 12) {
    throw std::invalid_argument(
        "polygonize: the voxel size and target must be positive, decimals 1 to 12");
  }
  const SequentialSmp sequential;

  auto contour = make<vtkFlyingEdges3D>();
  contour->SetInputData(sample(shape, options.voxel_size));
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  const vtkIdType polygonized = contour->GetOutput()->GetNumberOfPolys();
  if (polygonized == 0) throw std::runtime_error("polygonize: the shape has no surface");

  // Windowed sinc smoothing removes the voxel staircase without shrinking the solid.
  auto smooth = make<vtkWindowedSincPolyDataFilter>();
  smooth->SetInputConnection(contour->GetOutputPort());
  smooth->SetNumberOfIterations(options.smoothing_iterations);
  smooth->SetPassBand(options.smoothing_pass_band);
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOn();
  smooth->NormalizeCoordinatesOn();

  auto decimate = make<vtkQuadricDecimation>();
  decimate->SetInputConnection(smooth->GetOutputPort());
  const double keep = static_cast<double>(options.target_triangles) / polygonized;
  decimate->SetTargetReduction(keep < 1.0 ? 1.0 - keep : 0.0);
  decimate->VolumePreservationOn();

  // Point normals without splitting (one normal per vertex, smooth shading), all facing out.
  auto normals = make<vtkPolyDataNormals>();
  normals->SetInputConnection(decimate->GetOutputPort());
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->Update();

  BoneMesh mesh = to_bone_mesh(normals->GetOutput(), options);
  const MeshTopology topology = analyze_topology(mesh);
  if (!topology.closed_and_oriented() || topology.volume <= 0.0) {
    throw std::runtime_error("polygonize: the surface is not closed and outward-facing (" +
                             topology.summary() + ")");
  }
  return mesh;
}

}  // namespace reconsim
