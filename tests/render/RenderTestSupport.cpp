#include "render/RenderTestSupport.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>

#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ModelReader.h"

namespace reconsim::test {

namespace fs = std::filesystem;

const Model& render_model() {
  static const Model model = load_model(shipped_model_dir()).model;
  return model;
}

double degrees(double d) {
  return d * M_PI / 180.0;
}

State pose(const Model& model, const std::vector<std::pair<std::string, double>>& values) {
  State state(model);
  for (const auto& [name, value] : values) {
    const int c = model.find_coordinate(name);
    if (c < 0) throw std::invalid_argument("no coordinate " + name);
    state.q[c] = value;
  }
  return state;
}

namespace {

// A closed, tapered tube from a to b (segment frame, metres): the test's stand-in
// for a bone, simple enough never to change.
BoneMesh capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  BoneMesh mesh;
  const Eigen::Vector3d axis = (b - a).normalized();
  Eigen::Vector3d u = axis.unitOrthogonal();
  Eigen::Vector3d v = axis.cross(u);
  const double profile[] = {0.55, 1.0, 0.75, 0.7, 0.8, 1.0, 0.55};
  const int rings = 7, sides = 14;
  for (int r = 0; r < rings; ++r) {
    const Eigen::Vector3d center = a + (b - a) * (r / double(rings - 1));
    for (int s = 0; s < sides; ++s) {
      const double t = 2 * M_PI * s / sides;
      mesh.vertices.push_back(center + radius * profile[r] * (std::cos(t) * u + std::sin(t) * v));
    }
  }
  const int first_cap = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(a - 0.3 * radius * axis);
  mesh.vertices.push_back(b + 0.3 * radius * axis);
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < sides; ++s) {
      const int i0 = r * sides + s, i1 = r * sides + (s + 1) % sides;
      mesh.polygons.push_back({i0, i1, i1 + sides, i0 + sides});
    }
  }
  for (int s = 0; s < sides; ++s) {
    mesh.polygons.push_back({first_cap, (s + 1) % sides, s});
    const int base = (rings - 1) * sides;
    mesh.polygons.push_back({first_cap + 1, base + s, base + (s + 1) % sides});
  }
  return mesh;
}

struct BoneShape {
  Eigen::Vector3d a, b;
  double radius;
};

const std::map<std::string, BoneShape>& test_bones() {
  static const std::map<std::string, BoneShape> bones{
      {"sacrum", {{-0.14, 0.0, 0.0}, {-0.16, -0.09, 0.0}, 0.035}},
      {"r_pelvis", {{-0.01, 0.0, 0.11}, {-0.08, -0.11, 0.075}, 0.024}},
      {"r_femur", {{0.0, 0.01, 0.0}, {-0.005, -0.39, 0.0}, 0.017}},
      {"r_tibia", {{0.0, -0.02, 0.0}, {0.0, -0.41, 0.0}, 0.019}},
      {"r_fibula", {{-0.012, -0.04, 0.035}, {-0.015, -0.42, 0.03}, 0.007}},
      {"r_pat", {{0.0, 0.0, 0.0}, {0.003, 0.045, 0.0}, 0.013}},
      {"r_talus", {{0.005, -0.005, 0.0}, {-0.035, -0.03, 0.005}, 0.015}},
      {"r_foot", {{0.01, 0.025, -0.01}, {0.17, 0.008, -0.01}, 0.021}},
      {"r_bofoot", {{0.0, 0.0, -0.005}, {0.05, -0.003, -0.005}, 0.011}},
  };
  return bones;
}

struct TestBoneFolder {
  fs::path folder;
  TestBoneFolder() {
    folder = fs::temp_directory_path() / ("reconsim_render_model_" + std::to_string(getpid()));
    fs::remove_all(folder);
    fs::create_directories(folder / "bones");
    fs::copy_file(shipped_joint_file(), folder / "lower_limb_1990.jnt");
    fs::copy_file(shipped_muscle_file(), folder / "lower_limb_1990.msl");
    for (const auto& [name, shape] : test_bones()) {
      write_bone_file(capsule(shape.a, shape.b, shape.radius), BoneFileFormat::Ascii1990,
                      (folder / "bones" / (name + ".asc")).string());
    }
  }
  ~TestBoneFolder() {
    std::error_code error;
    fs::remove_all(folder, error);
  }
};

}  // namespace

const std::string& test_bone_model_folder() {
  static const TestBoneFolder bones;
  static const std::string folder = bones.folder.string();
  return folder;
}

render::RenderOptions small_options() {
  render::RenderOptions options;
  options.width = 320;
  options.height = 240;
  return options;
}

std::string render_output_dir() {
  const std::string dir = RECONSIM_RENDER_OUTPUT_DIR;
  fs::create_directories(dir);
  return dir;
}

Image read_png(const std::string& path) {
  Image image;
  vtkNew<vtkPNGReader> reader;
  if (!fs::is_regular_file(path) || !reader->CanReadFile(path.c_str())) {
    ADD_FAILURE() << "not a readable PNG: " << path;
    return image;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  image.width = dims[0];
  image.height = dims[1];
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
  if (!scalars) {
    ADD_FAILURE() << "not an 8-bit PNG: " << path;
    return image;
  }
  const int components = scalars->GetNumberOfComponents();
  image.rgb.resize(3 * static_cast<std::size_t>(image.width) * image.height);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(image.width) * image.height; ++i) {
    for (int c = 0; c < 3; ++c) {
      image.rgb[3 * i + c] = scalars->GetValue(i * components + std::min(c, components - 1));
    }
  }
  return image;
}

namespace {

void write_rgb_png(const Image& image, const std::string& path) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  std::copy(image.rgb.begin(), image.rgb.end(), out);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->Write();
}

}  // namespace

::testing::AssertionResult matches_baseline(const std::string& name,
                                            const std::string& image_path) {
  const std::string baseline = std::string(RECONSIM_RENDER_BASELINE_DIR) + "/" + name + ".png";
  const char* update = std::getenv("RECONSIM_UPDATE_BASELINES");
  if (update && std::string(update) == "1") {
    fs::create_directories(RECONSIM_RENDER_BASELINE_DIR);
    fs::copy_file(image_path, baseline, fs::copy_options::overwrite_existing);
    std::cout << "[ baseline ] wrote " << baseline << "\n";
    return ::testing::AssertionSuccess();
  }
  const Image actual = read_png(image_path);
  const std::string kept = render_output_dir() + "/" + name + ".png";
  std::error_code error;
  fs::copy_file(image_path, kept, fs::copy_options::overwrite_existing, error);
  if (!fs::is_regular_file(baseline)) {
    return ::testing::AssertionFailure()
           << "no baseline " << baseline << "; the image is " << kept
           << " (make baselines deliberately: RECONSIM_UPDATE_BASELINES=1 test_render)";
  }
  const Image expected = read_png(baseline);
  if (actual.width != expected.width || actual.height != expected.height) {
    return ::testing::AssertionFailure()
           << "size " << actual.width << "x" << actual.height << " differs from the baseline's "
           << expected.width << "x" << expected.height << "; the image is " << kept;
  }
  constexpr int kChannelTolerance = 40;
  constexpr double kPixelFraction = 0.005;
  Image difference = actual;
  std::size_t differing = 0;
  const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(int(actual.rgb[3 * p + c]) - int(expected.rgb[3 * p + c])));
    }
    if (worst > kChannelTolerance) ++differing;
    // Differences amplified, red where a pixel fails the tolerance.
    const unsigned char level = static_cast<unsigned char>(std::min(255, worst * 4));
    difference.rgb[3 * p + 0] = worst > kChannelTolerance ? 255 : level;
    difference.rgb[3 * p + 1] = worst > kChannelTolerance ? 0 : level;
    difference.rgb[3 * p + 2] = worst > kChannelTolerance ? 0 : level;
  }
  const double fraction = double(differing) / double(pixels);
  if (fraction > kPixelFraction) {
    const std::string diff_path = render_output_dir() + "/" + name + ".diff.png";
    write_rgb_png(difference, diff_path);
    return ::testing::AssertionFailure()
           << differing << " of " << pixels << " pixels (" << 100.0 * fraction << "%) differ from "
           << baseline << " by more than " << kChannelTolerance << "; image: " << kept
           << ", difference: " << diff_path;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace reconsim::test
