find_package(Catch2 REQUIRED)
include(Catch)

# One executable for the whole suite: CGAL translation units compile slowly, so
# the test cases share one link and ctest runs each of them as its own test.
add_executable(test_gaussian_sphere_sampling
  test_main.cpp
  test_gauss_sphere.cpp
  test_feature_detection.cpp
  test_persistence.cpp
  test_approximation_stages.cpp
  test_approximation.cpp
  test_gsa_reading.cpp
  test_gsa_measures.cpp
  test_openmesh.cpp)
gss_program(test_gaussian_sphere_sampling)
# gsa's reading and measures (examples/Gaussian_sphere_sampling/gsa) are tested here too.
target_include_directories(test_gaussian_sphere_sampling PRIVATE
  ${PROJECT_SOURCE_DIR}/examples/Gaussian_sphere_sampling/gsa)
# OpenMesh through CGAL's graph adaptors (test_openmesh.cpp): OpenMesh's own
# package config, not CGAL's FindOpenMesh module.
find_package(OpenMesh CONFIG REQUIRED)
target_link_libraries(test_gaussian_sphere_sampling PRIVATE Catch2::Catch2 OpenMeshCore)
# With CGAL's and the package's assertions, whatever the build type: a user's
# debug build has them, and a Release build of the tests would never run them.
target_compile_options(test_gaussian_sphere_sampling PRIVATE -UNDEBUG)
catch_discover_tests(test_gaussian_sphere_sampling)

# The installed package, found by another project with find_package: with CGAL
# where this build found it, and with a copy of that CGAL in another prefix.
foreach(location system relocated)
  set(name install_and_find_package)
  if(location STREQUAL "relocated")
    set(name find_package_relocated_cgal)
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/find_package_consumer
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/find_package_consumer_${location}
                   -DCGAL_LOCATION=${location} -DPROJECT_VERSION=${PROJECT_VERSION}
                   -DCGAL_INCLUDE_DIR=${gss_cgal_include_dir} -DCGAL_CONFIG_DIR=${CGAL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package_consumer/run.cmake)
endforeach()

# The command-line tool, end to end, with bad input of every kind.
add_test(NAME gsa_command_line
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_gsa.sh $<TARGET_FILE:gsa> ${GSS_DATA_DIR}
                 ${PROJECT_BINARY_DIR}/gsa_cli_test)
