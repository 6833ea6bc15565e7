// The one way ReconSim replaces a file: every writer (models, bones, motions, CSV
// and JSON results, procedures, images, movies, plots) goes through here, so a
// failed or interrupted write never leaves a half-written file or destroys the
// file that was there.
//
// The text goes to a new temporary file in the target's folder, created the way
// mkstemp does (a unique name, opened exclusively: it can never be a file of the
// user's, such as "path.tmp"), is synced to disk, and is renamed over the target in
// one step. On any failure the temporary file is removed and the first error is
// the one reported. Messages read "cannot write PATH: reason", with no "error:"
// label: the program's one error printer adds that.
#pragma once

#include <functional>
#include <string>

namespace reconsim {

// Writes `text` to `path` atomically. Throws std::runtime_error naming the path.
void write_file_atomically(const std::string& path, const std::string& text);

// The same for writers that can only write to a file name (VTK's image, movie and
// vector writers): `fill` is given the temporary file's path, must write the whole
// file there, and throws if it cannot; its exception reaches the caller unchanged
// (after the temporary file is removed).
void write_file_atomically_with(const std::string& path,
                                const std::function<void(const std::string& temporary)>& fill);

}  // namespace reconsim
