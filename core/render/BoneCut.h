// Cutting a bone surface along a plane into two closed, capped fragments: the meshes of an
// osteotomy's fixed and moving parts (Delp 1990, section 3.4, "a bone-cutting tool ... to
// orient a cutting plane in order to cut and reposition sections of bone"). No VTK types
// here; the clipping is VTK's vtkClipClosedSurface.
//
// The plane and the meshes are in the same frame (the segment's), in its length unit
// (metres in a model). The normal need not be unit length.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "reconsim/model/BoneMesh.h"

namespace reconsim::render {

// The two closed pieces of a cut bone. `below` is the side the plane's normal points away
// from ((x - point) . normal < 0), `above` the side it points to; each is closed by a flat
// cap on the plane. Both are triangle meshes, oriented outward (counter-clockwise seen
// from outside), every edge in exactly two triangles, with the cap's rim sharing the
// side's vertices. They have no vertex normals: the rim is a sharp crease that one normal
// per vertex cannot hold (render::to_poly_data computes normals and splits edges sharper
// than 60 degrees).
struct BoneFragments {
  BoneMesh below;
  BoneMesh above;
};

// Cuts one bone. Throws std::invalid_argument, before any clipping, for a point or normal
// that is not finite, a zero normal, an empty mesh, a mesh that is not closed and
// consistently oriented (the message names the first open edge or other defect, see
// model/MeshFacts.h), and a plane that misses the bone (the message says on which side the
// whole bone lies). Polygons of any size are triangulated first; a mesh whose polygons all
// face inward is turned outward. Throws std::runtime_error in the rare case VTK cannot
// close a cap (a self-intersecting surface), rather than return an open fragment.
BoneFragments cut_bone(const BoneMesh& mesh, const Eigen::Vector3d& point,
                       const Eigen::Vector3d& normal);

// The bones of one segment cut by the same plane. below[i] and above[i] are the parts of
// meshes[i]; a bone the plane misses goes whole (unchanged) to its side and leaves the
// other one empty, as does an empty mesh to both. Only the bones the plane crosses must be
// closed. Throws std::invalid_argument like cut_bone (naming the bone by its index), and
// when the plane leaves every bone on one side, or there is no polygon at all.
struct SegmentFragments {
  std::vector<BoneMesh> below;
  std::vector<BoneMesh> above;
};
SegmentFragments cut_bones(const std::vector<BoneMesh>& meshes, const Eigen::Vector3d& point,
                           const Eigen::Vector3d& normal);

}  // namespace reconsim::render
