#include "render/ImageWriter.h"

#include <unistd.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>

namespace reconsim::render {

namespace fs = std::filesystem;

vtkSmartPointer<vtkRenderWindow> make_offscreen_window(vtkRenderer* renderer, int width,
                                                       int height) {
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  return window;
}

std::string temporary_path_for(const std::string& path) {
  static std::atomic<int> counter{0};
  return path + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

void check_writable(const std::string& path) {
  if (path.empty()) throw std::runtime_error("no output file named");
  std::error_code error;
  if (fs::is_directory(path, error)) {
    throw std::runtime_error(path + ": error: is a folder, not a file");
  }
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::is_directory(folder, error)) {
    throw std::runtime_error(path + ": error: the folder '" + folder.string() + "' does not exist");
  }
  if (access(folder.c_str(), W_OK) != 0) {
    throw std::runtime_error(path + ": error: the folder '" + folder.string() +
                             "' is not writable");
  }
}

void write_png(vtkRenderWindow* window, const std::string& path) {
  check_writable(path);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();  // off-screen: the image is in the back buffer
  grab->Update();

  const std::string temporary = temporary_path_for(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(temporary.c_str());
  writer->Write();
  std::error_code error;
  if (writer->GetErrorCode() != vtkErrorCode::NoError) {
    fs::remove(temporary, error);
    throw std::runtime_error(path + ": error: cannot write the image (" +
                             vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")");
  }
  fs::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error(path + ": error: cannot write the image: " + error.message());
  }
}

}  // namespace reconsim::render
