// Turns an implicit solid into a smooth, closed triangle mesh with vertex normals: the solid's
// distance sampled on a regular grid, its zero level polygonized (flying edges), smoothed
// (windowed sinc), decimated (quadric error) to a target size, and given outward normals.
#pragma once

#include "reconsim/geometry/ImplicitShape.h"
#include "reconsim/model/BoneMesh.h"

namespace reconsim {

struct SurfaceOptions {
  double voxel_size = 0.001;    // grid spacing, metres
  int target_triangles = 3000;  // after decimation (the polygonized surface has more)
  int smoothing_iterations = 20;
  double smoothing_pass_band = 0.05;  // windowed sinc: lower is smoother
  // Coordinates and normals are rounded to these many decimals, which keeps the files short
  // ("0.0348", not "0.034800000000000005") and their text independent of the last bits of the
  // floating-point pipeline.
  int coordinate_decimals = 5;  // metres: 0.01 mm
  int normal_decimals = 4;
};

// The surface of the solid, as triangles with outward vertex normals. VTK's parallel
// (SMP) backend is switched to sequential for the duration, so the output does not depend
// on thread scheduling. Throws std::invalid_argument for an empty shape or bad options and
// std::runtime_error if the result is not a closed, consistently oriented surface.
BoneMesh polygonize(const ImplicitShape& shape, const SurfaceOptions& options);

}  // namespace reconsim
