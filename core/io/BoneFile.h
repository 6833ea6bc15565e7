// SIMM bone files: the polygon meshes of bone surfaces (Delp 1990, Appendix C).
//
// Two text formats:
//   Ascii1990  the dissertation's format:  "nv np", then nv lines "x y z", then np lines
//              "n i1 ... in" with 1-based vertex indices.
//   NormAscii  the format SIMM's `norm` program writes: a line "NORM_ASCII", "nv np", the bounding
//              box "xmin xmax ymin ymax zmin zmax", nv lines "x y z nx ny nz", then np lines
//              "n i0 ... i(n-1)" with 0-based indices.
// The reader is line-oriented (one vertex or polygon per line), which lets it point at the exact
// line of a problem. Parenthesised remarks on a single line, like those in the dissertation's
// printed example ("(number of vertices, number of polygons)", "( X Y Z )"), are ignored, as are
// blank lines. Every problem is reported as a ParseError naming the file, line and column.
#pragma once

#include <iosfwd>
#include <string>

#include "reconsim/model/BoneMesh.h"

namespace reconsim {

enum class BoneFileFormat { Ascii1990, NormAscii };

// Reads and parses a bone file; the format is detected from the content (a leading NORM_ASCII).
// Throws ParseError, also when the file cannot be read (with line 0).
BoneMesh read_bone_file(const std::string& path);

// Parses the text of a bone file; file_name is only used in error messages.
BoneMesh parse_bone_file(const std::string& text, const std::string& file_name);

// Writes a mesh as bytes that depend only on the mesh (numbers in the shortest form that reads
// back exactly, '\n' line ends, no remarks), so a write then read gives back an equal mesh.
// Ascii1990 drops normals. NormAscii writes the mesh's normals, or, if it has none, area-weighted
// unit normals computed from the polygons (SIMM expects normals in this format).
// Throws std::invalid_argument if the mesh cannot be written faithfully (an index out of range,
// a polygon with fewer than 3 vertices, a normal count other than 0 or one per vertex, a
// non-finite coordinate), before writing anything; std::runtime_error if the stream fails.
void write_bone_file(const BoneMesh& mesh, BoneFileFormat format, std::ostream& out);

// Writes through write_file_atomically (AtomicFile.h), so a failed write never destroys an
// existing file. Throws like the stream version, std::runtime_error naming the path otherwise.
void write_bone_file(const BoneMesh& mesh, BoneFileFormat format, const std::string& path);

}  // namespace reconsim
