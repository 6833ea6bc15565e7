// Off-screen render windows and writing what they show to PNG files.
#pragma once

#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkRenderer;

namespace reconsim::render {

// An off-screen window of the given size showing `renderer` (needs a display:
// see PrivateDisplay). No multisampling: edges are smoothed by the renderer's FXAA.
vtkSmartPointer<vtkRenderWindow> make_offscreen_window(vtkRenderer* renderer, int width,
                                                       int height);

// Renders the window and writes its image as a PNG through write_file_atomically_with
// (io/AtomicFile.h), so a failure never leaves a half-written image (and never
// touches an existing one). Throws
// std::runtime_error naming the path when the folder is missing or unwritable
// or the write fails.
void write_png(vtkRenderWindow* window, const std::string& path);

// Throws std::runtime_error when `path` cannot be written (its folder is missing
// or not writable, or it is a folder): checked before any rendering starts.
void check_writable(const std::string& path);

}  // namespace reconsim::render
