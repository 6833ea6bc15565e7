// The two dialects of SIMM's joint and muscle files.
//
// Simm1990: the files of Delp's dissertation (Appendices A and B):
//   `beginjoint (PARENT,CHILD)` with `name`, `begincoordinate`, `force_max`,
//   `tx 1 constant v` (a count of terms first), `ranges 1 q (lo, hi)`;
//   kinematic functions, constant rotations and via-point ranges in RADIANS,
//   coordinate ranges in degrees.
// Simm: the later SIMM dialect (SIMM 4 onwards):
//   `beginjoint NAME` with `segments PARENT CHILD`, `begingencoord`, `max_force`,
//   `tx constant v`, `range q (lo, hi)`; DEGREES for everything rotational.
//
// A file reveals its dialect by the first of these markers it contains:
//   1990: `beginjoint (`, `begincoordinate`, `begincoord`, `force_max`, `ranges`;
//   later: `begingencoord`, `segments`, `max_force`, `range` inside a point list.
// A joint file with none of them (no joints, no coordinates) reads as the later
// dialect. The muscle file is read in the joint file's dialect.
#pragma once

namespace reconsim {

enum class Dialect { Simm1990, Simm };

inline const char* to_string(Dialect d) { return d == Dialect::Simm1990 ? "simm1990" : "simm"; }

}  // namespace reconsim
