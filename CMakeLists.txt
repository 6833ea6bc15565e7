cmake_minimum_required(VERSION 3.25)
# C is enabled as well as C++: Debian's VTK config (used by the rendering layer)
# needs MPI::MPI_C.
project(ReconSim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The core libraries are linked into the tool-plugin SDK's shared library, so
# they are compiled position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(RECONSIM_BUILD_GUI "Build the Qt host and tool plugins" ON)
option(RECONSIM_BUILD_RENDER "Build the VTK rendering layer (core/geometry, core/render)" ON)
option(RECONSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RECONSIM_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(RECONSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra)
if(RECONSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Shipped resources are copied beside the binaries (build/share/reconsim), where
# the programs look for them relative to their own location.
set(RECONSIM_SHARE_DIR ${CMAKE_BINARY_DIR}/share/reconsim)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
if(RECONSIM_BUILD_RENDER)
  # Only the VTK modules we use: each one adds link time and start-up time.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonTransforms CommonExecutionModel
    FiltersCore FiltersGeneral FiltersSources FiltersModeling FiltersHybrid FiltersGeometry
    ImagingCore ImagingGeneral
    IOGeometry IOXML IOPLY IOImage IOMovie IOOggTheora
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
    InteractionStyle
    ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2 IOExport IOExportPDF)
endif()
if(RECONSIM_BUILD_GUI)
  if(NOT RECONSIM_BUILD_RENDER)
    message(FATAL_ERROR "RECONSIM_BUILD_GUI needs RECONSIM_BUILD_RENDER")
  endif()
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport Test)
  find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingQt InteractionWidgets)
endif()

add_subdirectory(core)
add_subdirectory(resources)
add_subdirectory(app)
if(RECONSIM_BUILD_GUI)
  add_subdirectory(plugins)
endif()

# Benchmarks first: the test suite runs each of them once, briefly.
if(RECONSIM_BUILD_BENCHMARKS AND NOT RECONSIM_SANITIZE)
  add_subdirectory(bench)
endif()
if(RECONSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
