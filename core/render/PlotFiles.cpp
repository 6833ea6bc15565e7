#include "reconsim/render/PlotFiles.h"

#include <vtkContextView.h>
#include <vtkNew.h>
#include <vtkPDFExporter.h>
#include <vtkRenderWindow.h>
#include <vtkSVGExporter.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "reconsim/io/AtomicFile.h"
#include "reconsim/render/ImageWriter.h"
#include "reconsim/render/PlotChart.h"
#include "reconsim/render/PrivateDisplay.h"

namespace reconsim::render {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// VTK's exporters report no errors: a file they left missing or empty is a failure.
void require_written(const std::string& temporary, const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(temporary, error) || fs::file_size(temporary, error) == 0) {
    throw std::runtime_error("cannot write the plot " + path + " (nothing was written)");
  }
}

void write_csv(const PlotData& data, const std::string& path) {
  write_file_atomically(path, plot_csv(data));
}

// The exporters write the context items (the chart) of the window's renderers as
// vectors: lines as paths, text as text.
template <class Exporter>
void export_vectors(vtkRenderWindow* window, const std::string& path, const char* title) {
  window->Render();
  write_file_atomically_with(path, [&](const std::string& temporary) {
    vtkNew<Exporter> exporter;
    if constexpr (std::is_same_v<Exporter, vtkSVGExporter>) {
      exporter->SetTextAsPath(false);  // searchable, selectable labels
      exporter->SetDrawBackground(true);
    }
    exporter->SetRenderWindow(window);
    exporter->SetFileName(temporary.c_str());
    exporter->SetTitle(title);
    exporter->Write();
    require_written(temporary, path);
  });
}

}  // namespace

const std::vector<std::string>& plot_file_extensions() {
  static const std::vector<std::string> extensions = {".png", ".svg", ".pdf", ".csv"};
  return extensions;
}

void validate_plot_file_options(const PlotFileOptions& options) {
  if (options.path.empty()) throw std::invalid_argument("no plot file named");
  const std::string extension = lower_extension(options.path);
  const auto& known = plot_file_extensions();
  if (std::find(known.begin(), known.end(), extension) == known.end()) {
    throw std::invalid_argument(options.path +
                                ": a plot file ends in .png, .svg, .pdf or .csv");
  }
  if (extension == ".csv") return;
  if (options.width < 16 || options.width > 8192 || options.height < 16 || options.height > 8192) {
    throw std::invalid_argument(options.path + ": the plot's size " +
                                std::to_string(options.width) + "x" +
                                std::to_string(options.height) + " is outside 16..8192");
  }
}

void write_plot(const PlotData& data, const PlotFileOptions& options) {
  write_plots(data, {options});
}

void write_plots(const PlotData& data, const std::vector<PlotFileOptions>& files) {
  if (data.curves.empty()) throw std::invalid_argument("the plot has no curves to draw");
  bool drawn = false;
  for (const PlotFileOptions& file : files) {
    validate_plot_file_options(file);
    check_writable(file.path);
    drawn = drawn || lower_extension(file.path) != ".csv";
  }
  std::unique_ptr<PrivateDisplay> display;
  std::unique_ptr<PlotChart> chart;
  if (drawn) {
    if (!PrivateDisplay::display_available()) display = std::make_unique<PrivateDisplay>();
    PrivateDisplay::require_reachable_display();
    chart = std::make_unique<PlotChart>();
    chart->set_data(data);
  }
  for (const PlotFileOptions& file : files) {
    const std::string extension = lower_extension(file.path);
    if (extension == ".csv") {
      write_csv(data, file.path);
      continue;
    }
    vtkRenderWindow* window = chart->view()->GetRenderWindow();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(file.width, file.height);
    chart->fit_legend(file.width, file.height);
    if (extension == ".png") {
      write_png(window, file.path);
    } else if (extension == ".svg") {
      export_vectors<vtkSVGExporter>(window, file.path, data.title.c_str());
    } else {
      export_vectors<vtkPDFExporter>(window, file.path, data.title.c_str());
    }
  }
}

}  // namespace reconsim::render
