#include "reconsim/render/ImageWriter.h"

#include <unistd.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <filesystem>
#include <stdexcept>

#include "reconsim/io/AtomicFile.h"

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

void check_writable(const std::string& path) {
  if (path.empty()) throw std::runtime_error("no output file named");
  std::error_code error;
  if (fs::is_directory(path, error)) {
    throw std::runtime_error(path + ": is a folder, not a file");
  }
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::is_directory(folder, error)) {
    throw std::runtime_error(path + ": the folder '" + folder.string() + "' does not exist");
  }
  if (access(folder.c_str(), W_OK) != 0) {
    throw std::runtime_error(path + ": the folder '" + folder.string() +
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

  write_file_atomically_with(path, [&](const std::string& temporary) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(temporary.c_str());
    writer->Write();
    if (writer->GetErrorCode() != vtkErrorCode::NoError) {
      throw std::runtime_error("cannot write the image " + path + " (" +
                               vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) +
                               ")");
    }
  });
}

}  // namespace reconsim::render
