#include "reconsim/render/BoneGeometry.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ParseError.h"

namespace reconsim::render {

namespace {

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// VTK readers report problems through vtkErrorMacro, which prints to the terminal
// unless someone observes ErrorEvent; an observer both silences that and lets us
// turn the first message into an exception with the file's name.
struct ErrorCatcher {
  std::string message;
  static void on_error(vtkObject*, unsigned long, void* client, void* call) {
    auto* self = static_cast<ErrorCatcher*>(client);
    if (self->message.empty() && call) self->message = static_cast<const char*>(call);
  }
};

std::string first_line(std::string text) {
  // vtkErrorMacro texts start with "ERROR: In file, line N\nvtkClass (0x...): message".
  const std::size_t colon = text.find("): ");
  if (colon != std::string::npos) text = text.substr(colon + 3);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

vtkSmartPointer<vtkPolyData> run_reader(vtkAlgorithm* reader, const std::string& path) {
  ErrorCatcher catcher;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&ErrorCatcher::on_error);
  callback->SetClientData(&catcher);
  reader->AddObserver(vtkCommand::ErrorEvent, callback);
  reader->AddObserver(vtkCommand::WarningEvent, callback);
  // The pipeline's own complaint ("returned failure for request") comes from the
  // executive, after the reader's message: silence it too.
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, callback);
  reader->Update();
  vtkPolyData* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!catcher.message.empty()) throw ParseError({path, 0, 0}, first_line(catcher.message));
  if (!output || output->GetNumberOfPoints() == 0 || output->GetNumberOfPolys() == 0) {
    throw ParseError({path, 0, 0}, "the file holds no surface polygons");
  }
  vtkSmartPointer<vtkPolyData> surface = vtkSmartPointer<vtkPolyData>::New();
  surface->ShallowCopy(output);
  return surface;
}

// Smooth shading needs point normals: SIMM ASCII files and most STL and OBJ files
// have none. Sharp edges (over 60 degrees) stay sharp.
vtkSmartPointer<vtkPolyData> with_normals(vtkPolyData* surface) {
  if (surface->GetPointData()->GetNormals()) return surface;
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(surface);
  normals->SetFeatureAngle(60.0);
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(normals->GetOutput());
  return result;
}

}  // namespace

vtkSmartPointer<vtkPolyData> to_poly_data(const BoneMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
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
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polygons);
  if (!mesh.normals.empty() && mesh.normals.size() == mesh.vertices.size()) {
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    normals->SetName("Normals");
    normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.normals.size()));
    for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
      const Eigen::Vector3d& n = mesh.normals[i];
      normals->SetTuple3(static_cast<vtkIdType>(i), n.x(), n.y(), n.z());
    }
    surface->GetPointData()->SetNormals(normals);
  }
  return with_normals(surface);
}

vtkSmartPointer<vtkPolyData> read_geometry(const std::string& path) {
  {
    // VTK's readers say little about a file that cannot be opened.
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw ParseError({path, 0, 0}, "cannot open the file");
  }
  const std::string extension = lower_extension(path);
  vtkSmartPointer<vtkPolyData> surface;
  if (extension == ".vtp") {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    surface = run_reader(reader.GetPointer(), path);
  } else if (extension == ".stl") {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(path.c_str());
    surface = run_reader(reader.GetPointer(), path);
  } else if (extension == ".obj") {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(path.c_str());
    surface = run_reader(reader.GetPointer(), path);
  } else if (extension == ".ply") {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(path.c_str());
    surface = run_reader(reader.GetPointer(), path);
  } else {
    const BoneMesh mesh = read_bone_file(path);  // throws ParseError with the line
    if (mesh.vertices.empty() || mesh.polygons.empty()) {
      throw ParseError({path, 0, 0}, "the bone file holds no polygons");
    }
    return to_poly_data(mesh);
  }
  return with_normals(surface);
}

namespace {

struct CacheEntry {
  std::uintmax_t size = 0;
  std::filesystem::file_time_type time;
  vtkSmartPointer<vtkPolyData> surface;
};
std::mutex cache_mutex;
std::map<std::string, CacheEntry> cache;

}  // namespace

void clear_geometry_cache() {
  std::lock_guard<std::mutex> lock(cache_mutex);
  cache.clear();
}

vtkSmartPointer<vtkPolyData> read_cached_geometry(const std::string& path) {
  namespace fs = std::filesystem;
  auto& mutex = cache_mutex;
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  const fs::file_time_type time = error ? fs::file_time_type{} : fs::last_write_time(path, error);
  if (!error) {
    std::lock_guard<std::mutex> lock(mutex);
    auto found = cache.find(path);
    if (found != cache.end() && found->second.size == size && found->second.time == time) {
      return found->second.surface;
    }
  }
  vtkSmartPointer<vtkPolyData> surface = read_geometry(path);
  if (!error) {
    std::lock_guard<std::mutex> lock(mutex);
    cache[path] = {size, time, surface};
  }
  return surface;
}

BoneMesh from_poly_data(vtkPolyData* surface) {
  BoneMesh mesh;
  vtkPoints* points = surface->GetPoints();
  const vtkIdType point_count = points ? points->GetNumberOfPoints() : 0;
  mesh.vertices.reserve(static_cast<std::size_t>(point_count));
  for (vtkIdType i = 0; i < point_count; ++i) {
    double xyz[3];
    points->GetPoint(i, xyz);
    mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  vtkCellArray* polygons = surface->GetPolys();
  mesh.polygons.reserve(static_cast<std::size_t>(polygons->GetNumberOfCells()));
  vtkNew<vtkIdList> cell;
  polygons->InitTraversal();
  while (polygons->GetNextCell(cell)) {
    std::vector<int> polygon(static_cast<std::size_t>(cell->GetNumberOfIds()));
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k) {
      polygon[static_cast<std::size_t>(k)] = static_cast<int>(cell->GetId(k));
    }
    mesh.polygons.push_back(std::move(polygon));
  }
  return mesh;
}

}  // namespace reconsim::render
