// Facts about a bone mesh as a surface: the volume it encloses and whether it is a
// closed, consistently oriented manifold, as a cut bone's fragments must be (Delp 1990,
// section 3.4: the bone-cutting tool). No VTK here, so the checks are independent of the
// clipping they test.
//
// Polygons of any size are taken as their fan triangulation (v0 v1 v2), (v0 v2 v3), ...,
// as MeshClosestPoint does; the diagonals of a fan are shared inside the polygon, so a
// polygon's topology is that of its boundary edges.
#pragma once

#include <optional>
#include <string>

#include "reconsim/model/BoneMesh.h"

namespace reconsim {

// The signed volume the surface encloses (divergence theorem over its triangles), in the
// cube of the mesh's length unit: positive when the polygons are counter-clockwise seen
// from outside (outward normals), negative when they all face in. Meaningful only for a
// closed, consistently oriented mesh (see find_manifold_problem). Zero for an empty mesh.
// Throws std::invalid_argument for a polygon with fewer than 3 vertices, an index out of
// range or a vertex that is not finite.
double enclosed_volume(const BoneMesh& mesh);

// The first reason the mesh is not closed, or nothing when every edge lies in exactly two
// polygons (whatever their orientation): what a clip into capped pieces needs.
// Example: "edge (3, 7) is in 1 polygon (polygon 12): the surface is open there".
// An empty mesh is reported ("the mesh has no polygons"). Throws like enclosed_volume.
std::optional<std::string> find_open_edge(const BoneMesh& mesh);

// The first reason the mesh is not a closed, consistently oriented 2-manifold, or nothing
// when it is one: no polygon repeats a vertex; every edge lies in exactly two polygons,
// which run along it in opposite directions (each directed edge used once); and the
// polygons around every vertex they use form a single fan (no two cones meeting at a
// point). Unused vertices are allowed. Throws like enclosed_volume.
std::optional<std::string> find_manifold_problem(const BoneMesh& mesh);

}  // namespace reconsim
