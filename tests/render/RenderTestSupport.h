// Shared pieces of the rendering tests: the shipped model, a model folder with
// simple test bones (so baselines do not change when the shipped surrogate bones
// are regenerated), PNG reading, and baseline comparison in the manner of
// vtkRegressionTestImage.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/render/Render.h"

namespace reconsim::test {

// The shipped 1990 lower limb, loaded once.
const Model& render_model();

// A folder holding copies of the shipped .jnt and .msl and, in bones/, simple
// capsule-like SIMM ASCII bones (one per bone file of the model), made once per
// test program run and removed at exit.
const std::string& test_bone_model_folder();

// The default pose of the model, with coordinates set by name (radians or metres).
State pose(const Model& model, const std::vector<std::pair<std::string, double>>& values = {});

double degrees(double d);

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row 0 is the bottom row, as VTK stores it
  std::array<int, 3> at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};
Image read_png(const std::string& path);  // fails the test (ADD_FAILURE) when unreadable

// Compares the PNG at `image_path` with baselines/<name>.png. Pixels differ when
// a channel differs by more than 40 (of 255); the test passes when at most 0.5%
// of the pixels differ (llvmpipe's rounding differs slightly between versions;
// a moved or recolored muscle changes far more). On failure the image and an
// amplified difference are written to render_failures/ and their paths printed.
// With RECONSIM_UPDATE_BASELINES=1 the image becomes the baseline instead.
::testing::AssertionResult matches_baseline(const std::string& name, const std::string& image_path);

// Where a test writes its images (in the build tree), created on first use.
std::string render_output_dir();

// Options for small baseline images with the test bones.
render::RenderOptions small_options();

}  // namespace reconsim::test
