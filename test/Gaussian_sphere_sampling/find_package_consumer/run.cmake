# Installs the package into a scratch prefix, then builds and runs the consumer
# project against it. Arguments: BUILD_DIR (the package's build), SOURCE_DIR
# (this folder), WORK_DIR (scratch), CGAL_LOCATION and PROJECT_VERSION.
#
# CGAL_LOCATION=system: CGAL as the package's build found it (Debian's in
# /usr/include, searched after every flag); builds the Parallel_tag consumer and
# the link-order programs, runs them, then checks the installed gsa.
# CGAL_LOCATION=relocated: a copy of that CGAL's headers (CGAL_INCLUDE_DIR) and
# CMake config (CGAL_CONFIG_DIR) in a scratch prefix, as a release tarball,
# conda, vcpkg or Homebrew would lay it out, found through -DCGAL_DIR; builds
# and runs the link-order programs, once as is and once with
# CMAKE_NO_SYSTEM_FROM_IMPORTED (CGAL's developer mode sets it).
cmake_minimum_required(VERSION 3.16)
function(gss_run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE r OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(r)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${r}): ${command}\n${out}")
  endif()
endfunction()

# Configures, builds and runs the consumer in build folder `build`.
function(gss_consumer build)
  gss_run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${build}" -DCMAKE_BUILD_TYPE=Release
          "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON ${ARGN})
  gss_run("${CMAKE_COMMAND}" --build "${build}")
  set(programs link_cgal_first link_package_first)
  if(NOT "-DCONSUMER_LINK_ORDER_ONLY=ON" IN_LIST ARGN)
    list(APPEND programs consumer)
  endif()
  foreach(program ${programs})
    gss_run("${build}/${program}")
  endforeach()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
gss_run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")

if(CGAL_LOCATION STREQUAL "system")
  gss_consumer("${WORK_DIR}/build")

  # The command-line tool is installed, and runs.
  set(gsa "${WORK_DIR}/prefix/bin/gsa")
  if(NOT EXISTS "${gsa}")
    message(FATAL_ERROR "cmake --install put no gsa into <prefix>/bin")
  endif()
  execute_process(COMMAND "${gsa}" --version RESULT_VARIABLE r OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REPLACE "." "\\." version_regex "${PROJECT_VERSION}")
  if(r OR NOT out MATCHES "(^|[^0-9.])${version_regex}([^0-9.]|$)")
    message(FATAL_ERROR "gsa --version exited with ${r} and printed '${out}' '${err}', not version ${PROJECT_VERSION}")
  endif()
elseif(CGAL_LOCATION STREQUAL "relocated")
  set(cgal "${WORK_DIR}/cgal")
  file(COPY "${CGAL_INCLUDE_DIR}/CGAL" DESTINATION "${cgal}/include")
  file(COPY "${CGAL_CONFIG_DIR}/" DESTINATION "${cgal}/lib/cmake/CGAL")
  foreach(mode default no_system_from_imported)
    set(build "${WORK_DIR}/build_${mode}")
    set(extra "")
    if(mode STREQUAL "no_system_from_imported")
      set(extra -DCMAKE_NO_SYSTEM_FROM_IMPORTED=ON)
    endif()
    gss_consumer("${build}" "-DCGAL_DIR=${cgal}/lib/cmake/CGAL" -DCONSUMER_LINK_ORDER_ONLY=ON ${extra})
    # The test means something only if the copy, not the system CGAL, was used.
    file(READ "${build}/compile_commands.json" commands)
    string(FIND "${commands}" "${cgal}/include" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the consumer did not compile against the relocated CGAL in ${cgal}")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "CGAL_LOCATION must be system or relocated, not '${CGAL_LOCATION}'")
endif()
