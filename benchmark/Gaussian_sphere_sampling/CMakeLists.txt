# Benchmark programs, run by hand (see the header comment of each); they are not
# part of the test suite.
add_executable(classification_throughput classification_throughput.cpp)
gss_program(classification_throughput)
add_executable(approximation_quality approximation_quality.cpp)
gss_program(approximation_quality)
# CGAL's Garland-Heckbert policies need Eigen; without it that peer is left out.
find_package(Eigen3 3.1.0 QUIET)
include(CGAL_Eigen3_support)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(approximation_quality PRIVATE CGAL::Eigen3_support)
endif()

# Against meshoptimizer (Debian: libmeshoptimizer-dev); skipped without it.
find_library(MESHOPT_LIB meshoptimizer)
find_path(MESHOPT_INCLUDE meshoptimizer.h)
if(MESHOPT_LIB AND MESHOPT_INCLUDE)
  add_executable(approximation_scaling approximation_scaling.cpp)
  gss_program(approximation_scaling)
  target_include_directories(approximation_scaling PRIVATE ${MESHOPT_INCLUDE})
  target_link_libraries(approximation_scaling PRIVATE ${MESHOPT_LIB})
else()
  message(STATUS "meshoptimizer not found: approximation_scaling is not built")
endif()
