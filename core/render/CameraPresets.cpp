#include "reconsim/render/CameraPresets.h"

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace reconsim::render {

View parse_view(const std::string& name) {
  if (name == "fitted") return View::Fitted;
  if (name == "anterior") return View::Anterior;
  if (name == "posterior") return View::Posterior;
  if (name == "lateral") return View::Lateral;
  if (name == "medial") return View::Medial;
  if (name == "superior") return View::Superior;
  if (name == "inferior") return View::Inferior;
  throw std::invalid_argument(
      "unknown view '" + name +
      "' (expected fitted, anterior, posterior, lateral, medial, superior or inferior)");
}

void view_directions(View view, double from[3], double up[3]) {
  auto set = [](double* v, double x, double y, double z) {
    v[0] = x;
    v[1] = y;
    v[2] = z;
  };
  set(up, 0, 1, 0);
  switch (view) {
    case View::Anterior:
      set(from, 1, 0, 0);
      break;
    case View::Posterior:
      set(from, -1, 0, 0);
      break;
    case View::Lateral:
      set(from, 0, 0, 1);
      break;
    case View::Medial:
      set(from, 0, 0, -1);
      break;
    case View::Superior:
      set(from, 0, 1, 0);
      set(up, 1, 0, 0);
      break;
    case View::Inferior:
      set(from, 0, -1, 0);
      set(up, 1, 0, 0);
      break;
    case View::Fitted:
      set(from, 0.6, 0.3, 1.0);
      vtkMath::Normalize(from);
      break;
  }
}

void apply_view(vtkRenderer* renderer, View view, const double bounds[6]) {
  double from[3], up[3];
  view_directions(view, from, up);
  double center[3], half[3];
  for (int i = 0; i < 3; ++i) {
    center[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
    half[i] = std::max(1e-3, 0.5 * (bounds[2 * i + 1] - bounds[2 * i]));
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  camera->SetViewUp(up);
  const double angle = 25.0;  // degrees, a little narrower than VTK's 30: less distortion
  camera->SetViewAngle(angle);

  // The box's extent across the screen, along the screen's right and up axes:
  // fitting that (rather than the bounding sphere, as ResetCamera does) fills the
  // picture with the model.
  double right[3];
  vtkMath::Cross(up, from, right);
  vtkMath::Normalize(right);
  double true_up[3];
  vtkMath::Cross(from, right, true_up);
  double extent_right = 0.0, extent_up = 0.0, extent_depth = 0.0;
  for (int i = 0; i < 3; ++i) {
    extent_right += std::abs(right[i]) * half[i];
    extent_up += std::abs(true_up[i]) * half[i];
    extent_depth += std::abs(from[i]) * half[i];
  }
  double aspect[2] = {1.0, 1.0};
  renderer->ComputeAspect();  // from the window's current size
  renderer->GetAspect(aspect);
  const double aspect_ratio = aspect[0] > 0 && aspect[1] > 0 ? aspect[0] / aspect[1] : 1.0;
  const double margin = 1.08;
  const double half_height = margin * std::max(extent_up, extent_right / aspect_ratio);
  const double distance =
      half_height / std::tan(vtkMath::RadiansFromDegrees(angle) / 2.0) + extent_depth;
  camera->SetPosition(center[0] + distance * from[0], center[1] + distance * from[1],
                      center[2] + distance * from[2]);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}

}  // namespace reconsim::render
