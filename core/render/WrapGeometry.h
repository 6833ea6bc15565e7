// Wrap surfaces as they are drawn: each object's shape as a closed triangle mesh in
// its own frame, and where that frame stands for a pose. The scene (Scene.h) draws
// these meshes semi-transparent, placed by wrap_to_root().
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/model/Wrap.h"

namespace reconsim::render {

// The object's shape in the wrap frame, centred at its origin, with outward point
// normals: a sphere of its radius; a cylinder of its radius along z from -length/2
// to length/2, closed by two caps; an ellipsoid of its three semi-axes; a torus
// whose tube (inner_radius) runs round the ring (outer_radius) in z = 0. Every
// vertex lies on the exact surface; `around` facets go round each circle (at
// least 8). Sizes are taken as they are (a bad object, wrap_object_problem(), still
// gives a mesh: drawing never throws).
vtkSmartPointer<vtkPolyData> wrap_surface(const WrapObject& object, int around = 48);

// The wrap frame in the root frame at the state's pose: the object's segment's
// placement times its own (WrapShapes.h's wrap_rotation and the translation).
// Identity placement of the segment when it is not in the state.
RigidTransform wrap_to_root(const WrapObject& object, const State& state);

}  // namespace reconsim::render
