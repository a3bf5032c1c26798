# Benchmark programs. benchmark/run_benchmarks.py runs them and writes
# benchmark/RESULTS.md; they are not part of the test suite, except for the
# smoke run below, which checks that the harness works (never timings).
add_executable(classification_throughput classification_throughput.cpp)
gss_program(classification_throughput)

# The peers are Debian packages: CGAL's own packages, Eigen (CGAL's
# Garland-Heckbert policies), libmeshoptimizer-dev and libopenmesh-dev.
find_package(Eigen3 3.1.0 REQUIRED)
include(CGAL_Eigen3_support)
find_package(OpenMesh CONFIG REQUIRED)  # Debian's config, not CGAL's FindOpenMesh module
find_library(MESHOPT_LIB meshoptimizer REQUIRED)
find_path(MESHOPT_INCLUDE meshoptimizer.h REQUIRED)

add_executable(approximation_quality approximation_quality.cpp)
gss_program(approximation_quality)
target_include_directories(approximation_quality PRIVATE ${MESHOPT_INCLUDE})
target_link_libraries(approximation_quality PRIVATE CGAL::Eigen3_support OpenMeshCore OpenMeshTools ${MESHOPT_LIB})
# The error-driven mode of approximate_triangle_mesh() (target_number_of_vertices,
# max_error, flip_edges): measured only in a build that has it, so that the
# harness builds with a library that has not.
option(GSS_BENCH_ERROR_DRIVEN "Measure the error-driven mode of approximate_triangle_mesh()" ON)
if(GSS_BENCH_ERROR_DRIVEN)
  target_compile_definitions(approximation_quality PRIVATE GSS_BENCH_ERROR_DRIVEN)
endif()

add_executable(approximation_scaling approximation_scaling.cpp)
gss_program(approximation_scaling)
target_include_directories(approximation_scaling PRIVATE ${MESHOPT_INCLUDE})
target_link_libraries(approximation_scaling PRIVATE ${MESHOPT_LIB})

# The whole harness (measures, whole-process runs, report, plots) on one
# small mesh, into the build tree: it fails when a method gives no measured
# output or a plot or the report is missing.
if(GSS_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME benchmark_harness_smoke
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/benchmark/run_benchmarks.py --mode smoke
                   --bin $<TARGET_FILE_DIR:approximation_quality> --data ${GSS_DATA_DIR}
                   --out ${PROJECT_BINARY_DIR}/benchmark_smoke)
endif()
