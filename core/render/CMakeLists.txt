# reconsim_render: the VTK scene of a model, its bone geometry, off-screen images and
# animations (no Qt). Render.h and PrivateDisplay.h hold no VTK types, for the
# command line and Lua; Scene.h is the VTK-level scene for the viewer.
file(GLOB RECONSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(reconsim_render ${RECONSIM_RENDER_SOURCES})
target_include_directories(reconsim_render PUBLIC ${RECONSIM_CORE_INCLUDE_DIR})
target_link_libraries(reconsim_render
  PUBLIC reconsim_io reconsim_plot reconsim_surgery
  PRIVATE
    VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::CommonExecutionModel
    VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::FiltersModeling
    VTK::FiltersHybrid VTK::FiltersGeometry VTK::ImagingCore VTK::ImagingGeneral
    VTK::IOGeometry VTK::IOXML VTK::IOPLY VTK::IOImage VTK::IOMovie VTK::IOOggTheora
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation
    VTK::InteractionStyle
    # The plot charts (PlotChart.h) and their files: PNG through the same off-screen
    # window, SVG and PDF through the vector exporters.
    VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
    VTK::IOExport VTK::IOExportPDF)
# The object factories (vtkRenderWindow::New -> vtkXOpenGLRenderWindow, ...) are
# registered by code the autoinit generates into this library's compilation, so a
# caller linking reconsim_render needs no VTK setup of its own.
vtk_module_autoinit(TARGETS reconsim_render MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore
  VTK::RenderingContextOpenGL2)

# The picture library of the Lua API (rs.render, rs.animate, rs.plot): VTK through
# reconsim_render, so not in reconsim_script; a program opens it through
# ScriptOptions::libraries where its scripts may draw.
add_subdirectory(lua)
