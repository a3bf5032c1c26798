cmake_minimum_required(VERSION 3.16)
project(Gaussian_sphere_sampling VERSION 0.1.0 LANGUAGES CXX)

# Header-only CGAL package: Gaussian sphere sampling based surface approximation.

option(GSS_BUILD_EXAMPLES "Build the example programs" ON)
option(GSS_BUILD_TESTS "Build the Catch2 test suite" ON)
option(GSS_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(GSS_WITH_TBB "Use TBB for CGAL::Parallel_tag" ON)
set(GSS_DATA_DIR "${PROJECT_SOURCE_DIR}/data/meshes" CACHE PATH
    "Folder of CGAL's data meshes (data/meshes of CGAL's data archive)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

find_program(GSS_CCACHE ccache)
if(GSS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${GSS_CCACHE}")
endif()

find_package(CGAL 5.5 REQUIRED)
include(GNUInstallDirs)
include(cmake/Gaussian_sphere_sampling_dependencies.cmake)
gss_cgal_includes_as_system()

add_library(Gaussian_sphere_sampling INTERFACE)
add_library(CGAL::Gaussian_sphere_sampling ALIAS Gaussian_sphere_sampling)
# The overlay directory comes first: it registers the package's named
# parameters with CGAL (see include/CGAL/Gaussian_sphere_sampling/named_parameters.h
# and cmake/Gaussian_sphere_sampling_dependencies.cmake).
target_include_directories(Gaussian_sphere_sampling INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/CGAL/Gaussian_sphere_sampling/internal/np_overlay>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/CGAL/Gaussian_sphere_sampling/internal/np_overlay>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Gaussian_sphere_sampling INTERFACE cxx_std_17)
target_link_libraries(Gaussian_sphere_sampling INTERFACE CGAL::CGAL)

# TBB for CGAL::Parallel_tag. The installed package config finds it again on
# the consumer's machine, hence BUILD_INTERFACE here.
set(GSS_HAS_TBB OFF)
if(GSS_WITH_TBB)
  gss_find_tbb(GSS_HAS_TBB)
endif()
if(GSS_HAS_TBB)
  target_link_libraries(Gaussian_sphere_sampling INTERFACE $<BUILD_INTERFACE:CGAL::TBB_support>)
endif()
message(STATUS "Gaussian_sphere_sampling: TBB support ${GSS_HAS_TBB}")

# --- install and package config, so that find_package(Gaussian_sphere_sampling) works
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Gaussian_sphere_sampling EXPORT Gaussian_sphere_sampling_targets)
set(GSS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Gaussian_sphere_sampling)
install(EXPORT Gaussian_sphere_sampling_targets NAMESPACE CGAL::
        FILE Gaussian_sphere_samplingTargets.cmake DESTINATION ${GSS_CMAKE_DIR})
configure_package_config_file(cmake/Gaussian_sphere_samplingConfig.cmake.in
  ${PROJECT_BINARY_DIR}/Gaussian_sphere_samplingConfig.cmake INSTALL_DESTINATION ${GSS_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/Gaussian_sphere_samplingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/Gaussian_sphere_samplingConfig.cmake
              ${PROJECT_BINARY_DIR}/Gaussian_sphere_samplingConfigVersion.cmake
              cmake/Gaussian_sphere_sampling_dependencies.cmake
        DESTINATION ${GSS_CMAKE_DIR})

# Programs of this project: warnings on (TBB comes with the package's target).
function(gss_program target)
  target_link_libraries(${target} PRIVATE CGAL::Gaussian_sphere_sampling)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_compile_definitions(${target} PRIVATE "GSS_DATA_DIR=\"${GSS_DATA_DIR}\"")
endfunction()

if(GSS_BUILD_TESTS)
  enable_testing()
endif()
if(GSS_BUILD_EXAMPLES)
  add_subdirectory(examples/Gaussian_sphere_sampling)
endif()
if(GSS_BUILD_TESTS)
  list(GET CGAL_INCLUDE_DIRS 0 gss_cgal_include_dir)  # the folder holding CGAL/
  add_subdirectory(test/Gaussian_sphere_sampling)
  # The package as it would sit in a CGAL branch: CGAL's list patched, no overlay.
  add_test(NAME cgal_branch_layout
           COMMAND ${CMAKE_COMMAND} -E env CXX=${CMAKE_CXX_COMPILER} CGAL_INCLUDE_DIR=${gss_cgal_include_dir}
                   bash ${PROJECT_SOURCE_DIR}/scripts/cgal_branch_check.sh ${PROJECT_BINARY_DIR}/cgal_branch_check)
endif()
if(GSS_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Gaussian_sphere_sampling)
endif()
add_subdirectory(doc)
