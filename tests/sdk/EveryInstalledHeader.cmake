# Installs the build into a fresh prefix and builds, out of tree and against
# find_package(ReconSim) alone, a plugin library with one translation unit per
# installed header, each including only that header (twice, for its include guard).
# A header that needs something the package does not give (a dependency the config
# does not find, a core header that is not installed) fails here, naming itself.
# The headers are read off the installed include folder, so a new one is covered
# without a list to keep.
#
#   cmake -DBUILD_DIR=build -DWORK=dir -DGENERATOR=... -DAPI_VERSION=1.1 [-DLAUNCHER=ccache]
#         -P EveryInstalledHeader.cmake
cmake_policy(VERSION 3.25)  # IN_LIST and the rest, as the project has them
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
set(project ${WORK}/every_header)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
list(SORT headers)
list(LENGTH headers count)
message("${count} installed headers")
foreach(header IN LISTS headers)
  # A part's own subfolder (core/model/muscles, core/model/wrap) keeps its name.
  if(NOT header MATCHES
     "^reconsim/(sdk|model|io|surgery|plot|render|geometry|script)/([a-z_]+/)?[A-Za-z0-9_]+\\.h$")
    message(FATAL_ERROR "installed outside reconsim/<part>/[folder/]Name.h: include/${header}")
  endif()
endforeach()
# The Lua bindings and pugixml's readers are not a plugin's business.
foreach(header "reconsim/script/LuaBinding.h" "reconsim/script/LuaExtensions.h"
               "reconsim/io/OsimXml.h")
  if(header IN_LIST headers)
    message(FATAL_ERROR "installed although no plugin needs it: include/${header}")
  endif()
endforeach()
foreach(header "reconsim/sdk/ToolPlugin.h" "reconsim/sdk/ModelSession.h"
               "reconsim/sdk/SdkVersion.h" "reconsim/model/Model.h")
  if(NOT header IN_LIST headers)
    message(FATAL_ERROR "not installed: include/${header}")
  endif()
endforeach()

set(sources "")
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER "${header}" name)
  file(WRITE ${project}/${name}.cpp
       "#include <${header}>\n#include <${header}>\nint reconsim_compiles_${name};\n")
  list(APPEND sources ${name}.cpp)
endforeach()
# The generated SdkVersion.h says the version the package does.
string(REPLACE "." ";" parts "${API_VERSION}")
list(GET parts 0 major)
list(GET parts 1 minor)
file(WRITE ${project}/version_matches_package.cpp "#include <reconsim/sdk/SdkVersion.h>
static_assert(reconsim::sdk::kApiMajor == EXPECTED_MAJOR && reconsim::sdk::kApiMinor == EXPECTED_MINOR,
              \"SdkVersion.h and the package disagree\");
")
list(APPEND sources version_matches_package.cpp)
list(JOIN sources " " source_list)
file(WRITE ${project}/CMakeLists.txt "cmake_minimum_required(VERSION 3.16)
project(EveryInstalledHeader LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ReconSim ${API_VERSION} REQUIRED)
if(NOT ReconSim_API_VERSION STREQUAL \"${API_VERSION}\")
  message(FATAL_ERROR \"the package says API \${ReconSim_API_VERSION}, the build ${API_VERSION}\")
endif()
add_library(every_header MODULE ${source_list})
target_link_libraries(every_header PRIVATE ReconSim::sdk)
target_compile_options(every_header PRIVATE -Wall -Wextra)
target_compile_definitions(every_header PRIVATE EXPECTED_MAJOR=${major} EXPECTED_MINOR=${minor})
")

set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(${CMAKE_COMMAND} -S ${project} -B ${project}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=RelWithDebInfo ${launcher})
run(${CMAKE_COMMAND} --build ${project}/build -j2)
message("every installed header compiles on its own against ReconSim::sdk")
