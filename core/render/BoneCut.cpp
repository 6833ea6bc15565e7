#include "reconsim/render/BoneCut.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkClipClosedSurface.h>
#include <vtkCommand.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "reconsim/model/MeshFacts.h"
#include "reconsim/render/BoneGeometry.h"

namespace reconsim::render {

namespace {

// Which sides of the plane the bone reaches. A vertex closer to the plane than a
// billionth of the bone's size counts as on it: a cut grazing the bone there would leave
// a sliver VTK cannot cap.
struct Reach {
  bool below = false;
  bool above = false;
};

Reach reach_of(const BoneMesh& mesh, const Eigen::Vector3d& point, const Eigen::Vector3d& unit) {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = -min;
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -lowest;
  for (const std::vector<int>& polygon : mesh.polygons) {
    for (int index : polygon) {
      const Eigen::Vector3d& vertex = mesh.vertices[index];
      min = min.cwiseMin(vertex);
      max = max.cwiseMax(vertex);
      const double distance = (vertex - point).dot(unit);
      lowest = std::min(lowest, distance);
      highest = std::max(highest, distance);
    }
  }
  const double on_plane = 1e-9 * (max - min).norm();
  Reach reach;
  reach.below = lowest < -on_plane;
  reach.above = highest > on_plane;
  return reach;
}

// The unit normal, or std::invalid_argument.
Eigen::Vector3d unit_normal(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  if (!point.allFinite()) throw std::invalid_argument("the cutting plane's point is not finite");
  if (!normal.allFinite()) throw std::invalid_argument("the cutting plane's normal is not finite");
  const double length = normal.stableNorm();  // no overflow for a normal of huge components
  if (!(length > 0.0)) {
    throw std::invalid_argument(
        "the cutting plane's normal is zero: it gives the plane no direction");
  }
  return normal / length;
}

// Checks the bone can be cut (polygons valid, closed, consistently oriented) and returns
// it facing outward, as vtkClipClosedSurface needs: the back of its faces is the solid.
BoneMesh outward_closed_mesh(const BoneMesh& mesh) {
  if (mesh.polygons.empty()) throw std::invalid_argument("the bone mesh has no polygons to cut");
  if (auto problem = find_manifold_problem(mesh)) {  // also rejects bad indices
    throw std::invalid_argument(
        "the bone mesh is not a closed surface, so its cut cannot be capped: " + *problem);
  }
  BoneMesh outward;
  outward.vertices = mesh.vertices;
  outward.polygons = mesh.polygons;
  if (enclosed_volume(mesh) < 0.0) {
    for (std::vector<int>& polygon : outward.polygons) {
      std::reverse(polygon.begin(), polygon.end());
    }
  }
  return outward;
}

// Triangles in double precision (BoneGeometry's to_poly_data keeps floats for drawing; a
// cut keeps the bone's own digits).
vtkSmartPointer<vtkPolyData> triangulated(const BoneMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    points->SetPoint(static_cast<vtkIdType>(i), v.x(), v.y(), v.z());
  }
  vtkNew<vtkCellArray> polygons;
  for (const std::vector<int>& polygon : mesh.polygons) {
    polygons->InsertNextCell(static_cast<vtkIdType>(polygon.size()));
    for (int index : polygon) polygons->InsertCellPoint(index);
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(polygons);
  // Polygons of more than three vertices are split (non-convex ones too) so that the clip
  // sees planar faces.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(surface);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkSmartPointer<vtkPolyData> result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(triangles->GetOutput());
  return result;
}

// VTK reports a cap it could not triangulate through an error or warning event; an
// observer turns it into our exception instead of a line on the terminal.
struct MessageCatcher {
  std::string message;
  static void on_message(vtkObject*, unsigned long, void* client, void* call) {
    auto* self = static_cast<MessageCatcher*>(client);
    if (self->message.empty() && call) self->message = static_cast<const char*>(call);
  }
};

// The part of `surface` on the side `unit` points to, capped, as triangles whose cap
// shares the rim's vertices. Throws std::runtime_error when it is not closed.
BoneMesh clipped_side(vtkPolyData* surface, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& unit, const char* side) {
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(point.x(), point.y(), point.z());
  plane->SetNormal(unit.x(), unit.y(), unit.z());
  vtkNew<vtkPlaneCollection> planes;
  planes->AddItem(plane);

  MessageCatcher catcher;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&MessageCatcher::on_message);
  callback->SetClientData(&catcher);

  vtkNew<vtkClipClosedSurface> clip;
  clip->SetInputData(surface);
  clip->SetClippingPlanes(planes);
  clip->GenerateFacesOn();
  clip->GenerateOutlineOff();
  clip->SetScalarModeToNone();
  clip->TriangulationErrorDisplayOn();
  clip->AddObserver(vtkCommand::ErrorEvent, callback);
  clip->AddObserver(vtkCommand::WarningEvent, callback);

  // The clipped faces are polygons (a triangle cut at two edges is a quad): triangles,
  // then points at the same place merged (the cap's with the rim's), and a triangle that
  // this shrinks to a line dropped.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clip->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->ConvertPolysToLinesOn();
  clean->ConvertLinesToPointsOn();
  clean->ConvertStripsToPolysOn();
  clean->Update();

  if (!catcher.message.empty()) {
    std::string message = catcher.message;
    const std::size_t colon = message.find("): ");  // "ERROR: In file, line N\nvtkClass (0x..): "
    if (colon != std::string::npos) message = message.substr(colon + 3);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) {
      message.pop_back();
    }
    throw std::runtime_error(std::string("the cut could not cap the fragment ") + side +
                             " the plane: " + message);
  }
  // Only the triangles: the cleaner turns degenerate ones into lines and points.
  vtkNew<vtkPolyData> only_triangles;
  only_triangles->SetPoints(clean->GetOutput()->GetPoints());
  only_triangles->SetPolys(clean->GetOutput()->GetPolys());
  vtkNew<vtkCleanPolyData> unused_points_dropped;
  unused_points_dropped->SetInputData(only_triangles);
  unused_points_dropped->PointMergingOff();
  unused_points_dropped->Update();
  BoneMesh fragment = from_poly_data(unused_points_dropped->GetOutput());

  if (auto problem = find_manifold_problem(fragment)) {
    throw std::runtime_error(
        std::string("the cut left the fragment ") + side +
        " the plane open (is the bone's surface self-intersecting?): " + *problem);
  }
  return fragment;
}

// Both sides of a bone already checked and turned outward (outward_closed_mesh).
BoneFragments cut_outward(const BoneMesh& outward, const Eigen::Vector3d& point,
                          const Eigen::Vector3d& unit) {
  const vtkSmartPointer<vtkPolyData> surface = triangulated(outward);
  BoneFragments fragments;
  fragments.above = clipped_side(surface, point, unit, "above");
  fragments.below = clipped_side(surface, point, -unit, "below");
  return fragments;
}

std::string missed(const Reach& reach) {
  return reach.above ? "the whole bone lies above it (on the side its normal points to)"
                     : "the whole bone lies below it (on the side its normal points away from)";
}

}  // namespace

BoneFragments cut_bone(const BoneMesh& mesh, const Eigen::Vector3d& point,
                       const Eigen::Vector3d& normal) {
  const Eigen::Vector3d unit = unit_normal(point, normal);
  const BoneMesh outward = outward_closed_mesh(mesh);  // checks before anything is measured
  const Reach reach = reach_of(outward, point, unit);
  if (!reach.below || !reach.above) {
    throw std::invalid_argument("the cutting plane misses the bone: " + missed(reach));
  }
  return cut_outward(outward, point, unit);
}

SegmentFragments cut_bones(const std::vector<BoneMesh>& meshes, const Eigen::Vector3d& point,
                           const Eigen::Vector3d& normal) {
  const Eigen::Vector3d unit = unit_normal(point, normal);
  SegmentFragments fragments;
  fragments.below.resize(meshes.size());
  fragments.above.resize(meshes.size());
  // Every bone is checked before any is clipped: a bad one costs no clipping time.
  std::vector<BoneMesh> to_cut(meshes.size());  // outward copies of the bones the plane crosses
  std::vector<bool> crossed(meshes.size(), false);
  bool any_polygon = false;
  Reach segment_reach;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const BoneMesh& mesh = meshes[i];
    if (mesh.polygons.empty()) continue;
    any_polygon = true;
    try {
      find_open_edge(mesh);  // here only to validate the polygons: an uncut bone may be open
      const Reach reach = reach_of(mesh, point, unit);
      segment_reach.below = segment_reach.below || reach.below;
      segment_reach.above = segment_reach.above || reach.above;
      if (reach.below && reach.above) {
        to_cut[i] = outward_closed_mesh(mesh);
        crossed[i] = true;
      } else {
        (reach.above ? fragments.above[i] : fragments.below[i]) = mesh;
      }
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("bone " + std::to_string(i) + " of the segment: " + error.what());
    }
  }
  if (!any_polygon) throw std::invalid_argument("the segment has no bone polygons to cut");
  if (!segment_reach.below || !segment_reach.above) {
    throw std::invalid_argument(
        "the cutting plane misses the segment's bones: " +
        std::string(segment_reach.above
                        ? "they all lie above it (on the side its normal points to)"
                        : "they all lie below it (on the side its normal points away from)"));
  }
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    if (!crossed[i]) continue;
    try {
      BoneFragments cut = cut_outward(to_cut[i], point, unit);
      fragments.below[i] = std::move(cut.below);
      fragments.above[i] = std::move(cut.above);
    } catch (const std::runtime_error& error) {
      throw std::runtime_error("bone " + std::to_string(i) + " of the segment: " + error.what());
    }
  }
  return fragments;
}

}  // namespace reconsim::render
