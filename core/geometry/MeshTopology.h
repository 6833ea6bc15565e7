// Checks of a bone mesh as a surface: is it closed, manifold and oriented, and how large.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "reconsim/model/BoneMesh.h"

namespace reconsim {

struct MeshTopology {
  std::size_t triangles = 0;
  std::size_t non_triangles = 0;         // polygons with more than 3 vertices
  std::size_t degenerate_triangles = 0;  // repeated vertex or (near-)zero area
  std::size_t boundary_edges = 0;        // used by one polygon only
  std::size_t non_manifold_edges = 0;    // used by more than two polygons
  std::size_t misoriented_edges = 0;     // two polygons traverse it in the same direction
  std::size_t unused_vertices = 0;
  std::size_t components = 0;     // connected by shared edges
  long euler_characteristic = 0;  // V - E + F over the used vertices (2 for a sphere)
  double volume = 0.0;            // signed: positive when the polygons face outward
  double area = 0.0;

  // Every edge in exactly two polygons, traversed once each way, no degenerate triangle.
  bool closed_and_oriented() const {
    return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0 &&
           degenerate_triangles == 0 && non_triangles == 0;
  }
  std::string summary() const;
};

// Triangles whose area is below min_area (m^2) count as degenerate.
MeshTopology analyze_topology(const BoneMesh& mesh, double min_area = 1e-12);

}  // namespace reconsim
