# An example tool plugin, built the way a third party builds one: against the
# installed SDK (find_package(ReconSim) and reconsim_add_plugin). In this source
# tree the same file builds it against the SDK target directly.
#
#   cmake -S plugins/example_moment_table -B build-mt -DCMAKE_PREFIX_PATH=/where/reconsim/is
#   cmake --build build-mt
#   reconsim --plugin-path build-mt
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(ReconSimMomentTable LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(ReconSim 1.0 REQUIRED)
  set(_output ${CMAKE_CURRENT_BINARY_DIR})
  set(_install ${ReconSim_PLUGIN_DIR})
else()
  set(_output ${RECONSIM_PLUGIN_OUTPUT_DIR})
  set(_install ${RECONSIM_INSTALL_PLUGINDIR})
endif()

reconsim_add_plugin(reconsim_moment_table
  SOURCES MomentTablePlugin.cpp MomentTablePlugin.h MomentTableWidget.cpp MomentTableWidget.h
          moment_table.json
  OUTPUT_DIRECTORY ${_output}
  INSTALL_DESTINATION ${_install})
