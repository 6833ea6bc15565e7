// Reading one bone surface into VTK: SIMM ASCII and NORM_ASCII (core/io/BoneFile.h),
// and VTP, STL, OBJ and PLY through VTK's readers. The surface stays in its
// segment's frame; the scene places it.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

#include "reconsim/model/BoneMesh.h"

namespace reconsim::render {

// A BoneMesh as polygons with point normals (computed when the mesh has none).
vtkSmartPointer<vtkPolyData> to_poly_data(const BoneMesh& mesh);

// The points and polygons of a surface as a BoneMesh (no normals, nothing merged).
BoneMesh from_poly_data(vtkPolyData* surface);

// Reads a bone file, by its extension (.vtp, .stl, .obj, .ply; anything else is
// read as a SIMM bone file). Throws ParseError naming the file (and the line, for
// SIMM files) when it cannot be read or holds no polygons.
vtkSmartPointer<vtkPolyData> read_geometry(const std::string& path);

// read_geometry, once per process for a file unchanged since (same size and
// modification time): a script that renders before and after surgery reads each
// bone once. The surface returned is shared: do not modify it. Thread-safe.
vtkSmartPointer<vtkPolyData> read_cached_geometry(const std::string& path);
// Forgets every cached surface (for measuring cold starts).
void clear_geometry_cache();

}  // namespace reconsim::render
