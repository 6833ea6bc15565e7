# The headers the installed SDK ships: the SDK's own (reconsim/sdk/) and the core
# headers a plugin needs, which are those the SDK headers and the built-in tools
# (plugins/) include, and what those include in turn, so that every installed header
# compiles on its own. Nothing else of core is installed: not the Lua bindings, not
# the readers built on pugixml, which would need dependencies the package does not
# find.
#
# The set is worked out when the project is installed, from the sources as they are
# then: a tool that starts using a core header ships it without a list to keep in
# step, and a header whose dependency the package does not find fails the
# out-of-tree test of every installed header (tests/sdk/).

# The "reconsim/..." headers `file` includes, with <> or "".
function(_reconsim_included_headers file out)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]reconsim/")
  set(found "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"](reconsim/[^>\"]+)[>\"].*$" "\\1"
           header "${line}")
    list(APPEND found "${header}")
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

# Where the header named "reconsim/<part>/Name.h" is in the tree: the SDK's in
# app/sdk (or generated into the build), core's in core/<part>.
function(_reconsim_header_file source_dir generated_dir header out)
  if(header MATCHES "^reconsim/sdk/")
    set(candidates "${source_dir}/app/sdk/${header}" "${generated_dir}/${header}")
  else()
    string(REGEX REPLACE "^reconsim/" "" in_core "${header}")
    set(candidates "${source_dir}/core/${in_core}")
  endif()
  foreach(candidate IN LISTS candidates)
    if(EXISTS "${candidate}")
      set(${out} "${candidate}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${out} "" PARENT_SCOPE)
endfunction()

# The closure described above, as "reconsim/<part>/Name.h" names, sorted.
function(reconsim_sdk_headers source_dir generated_dir out)
  file(GLOB sdk_files "${source_dir}/app/sdk/reconsim/sdk/*.h" "${generated_dir}/reconsim/sdk/*.h")
  set(pending "")
  foreach(file IN LISTS sdk_files)
    get_filename_component(name "${file}" NAME)
    list(APPEND pending "reconsim/sdk/${name}")
  endforeach()
  file(GLOB_RECURSE tool_files "${source_dir}/plugins/*.h" "${source_dir}/plugins/*.cpp")
  foreach(file IN LISTS tool_files)
    _reconsim_included_headers("${file}" included)
    list(APPEND pending ${included})
  endforeach()
  set(done "")
  while(pending)
    list(POP_FRONT pending header)
    # list(FIND), not IN_LIST: install scripts run without the project's policies.
    list(FIND done "${header}" at)
    if(NOT at EQUAL -1)
      continue()
    endif()
    _reconsim_header_file("${source_dir}" "${generated_dir}" "${header}" file)
    if(NOT file)
      message(FATAL_ERROR "the SDK needs ${header}, which is neither in app/sdk nor in core")
    endif()
    list(APPEND done "${header}")
    _reconsim_included_headers("${file}" included)
    list(APPEND pending ${included})
  endwhile()
  list(SORT done)
  set(${out} "${done}" PARENT_SCOPE)
endfunction()

# Installs them below `destination` (PREFIX/include), each in its reconsim/<part>/
# folder; called by `cmake --install` (DESTDIR is honoured by file(INSTALL)).
function(reconsim_install_sdk_headers source_dir generated_dir destination)
  reconsim_sdk_headers("${source_dir}" "${generated_dir}" headers)
  foreach(header IN LISTS headers)
    _reconsim_header_file("${source_dir}" "${generated_dir}" "${header}" file)
    get_filename_component(folder "${header}" DIRECTORY)
    file(INSTALL DESTINATION "${destination}/${folder}" TYPE FILE FILES "${file}")
  endforeach()
endfunction()
