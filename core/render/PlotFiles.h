// Plot files for the command line and Lua: PNG (rendered off-screen), SVG and
// PDF (vector, through VTK's exporters) and CSV. No VTK types here.
//
// Like Render.h, PNG, SVG and PDF need an X display (Debian's VTK renders only
// through X): with DISPLAY unset or empty write_plot starts a private Xvfb for the
// call (PrivateDisplay.h). CSV needs none.
#pragma once

#include <string>
#include <vector>

#include "reconsim/plot/PlotData.h"

namespace reconsim::render {

struct PlotFileOptions {
  std::string path;  // the format is the extension: .png .svg .pdf .csv (any case)
  int width = 800;   // pixels (points for PDF), 16..8192; unused for CSV
  int height = 600;
};

// The accepted extensions: ".png", ".svg", ".pdf", ".csv".
const std::vector<std::string>& plot_file_extensions();

// Throws std::invalid_argument for an unknown extension or a size out of range.
void validate_plot_file_options(const PlotFileOptions& options);

// Writes the plot to a temporary file beside options.path and renames it over
// the path once complete, so a failure never destroys an existing file. Throws
// std::invalid_argument for bad options or a plot without curves,
// std::runtime_error when the file cannot be written or no display can be had.
void write_plot(const PlotData& data, const PlotFileOptions& options);

// The same for several files of one plot, drawn once (one display, one chart).
void write_plots(const PlotData& data, const std::vector<PlotFileOptions>& files);

}  // namespace reconsim::render
