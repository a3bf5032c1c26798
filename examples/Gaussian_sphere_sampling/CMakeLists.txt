# Each example is also run by the test suite on one of CGAL's real meshes.
foreach(example detect_features feature_persistence approximate_surface_mesh approximate_polyhedron
                user_property_maps)
  add_executable(${example} ${example}.cpp)
  gss_program(${example})
endforeach()
add_executable(approximate_to_vertex_count approximate_to_vertex_count.cpp)
gss_program(approximate_to_vertex_count)

if(GSS_BUILD_TESTS)
  add_test(NAME example_detect_features
           COMMAND detect_features ${GSS_DATA_DIR}/fandisk.off 3 1 ${PROJECT_BINARY_DIR}/fandisk_gauss_triangles.ply)
  set_tests_properties(example_detect_features PROPERTIES
    PASS_REGULAR_EXPRESSION "feature edges: [1-9][0-9]*")
  add_test(NAME example_approximate_surface_mesh
           COMMAND approximate_surface_mesh ${GSS_DATA_DIR}/fandisk.off 2 0)
  set_tests_properties(example_approximate_surface_mesh PROPERTIES
    PASS_REGULAR_EXPRESSION "output: [1-9][0-9]* vertices, [1-9][0-9]* faces, 2-manifold and oriented")
  add_test(NAME example_approximate_polyhedron
           COMMAND approximate_polyhedron ${GSS_DATA_DIR}/triceratops.off 2)
  set_tests_properties(example_approximate_polyhedron PROPERTIES
    PASS_REGULAR_EXPRESSION "Surface_mesh: [1-9][0-9]* vertices, [1-9][0-9]* faces, 2-manifold and oriented")
  add_test(NAME example_user_property_maps
           COMMAND user_property_maps ${GSS_DATA_DIR}/fandisk.off 3)
  set_tests_properties(example_user_property_maps PROPERTIES
    PASS_REGULAR_EXPRESSION "stretched: [1-9][0-9]* feature vertices, [1-9][0-9]* Gauss triangles pierced")
  # A level beyond the Gauss sphere's is a bad argument: exit code 1, as the
  # examples' header comments document.
  foreach(example approximate_polyhedron user_property_maps)
    add_test(NAME example_${example}_bad_level
             COMMAND sh -c "\"$0\" \"$1\" 9; test $? -eq 1" $<TARGET_FILE:${example}> ${GSS_DATA_DIR}/fandisk.off)
  endforeach()
  add_test(NAME example_feature_persistence
           COMMAND feature_persistence ${GSS_DATA_DIR}/triceratops.off 3 50)
  set_tests_properties(example_feature_persistence PROPERTIES
    PASS_REGULAR_EXPRESSION "persistent edges: [1-9][0-9]*")
  add_test(NAME example_approximate_to_vertex_count
           COMMAND approximate_to_vertex_count ${GSS_DATA_DIR}/fandisk.off 200)
  set_tests_properties(example_approximate_to_vertex_count PROPERTIES
    PASS_REGULAR_EXPRESSION "output: 200 vertices, [1-9][0-9]* faces\nHausdorff distance: ")
  # A PLY file of integer coordinates, on which CGAL 5.5's reader crashes: each
  # example refuses it with exit code 2 and says why (read_example_mesh.h).
  foreach(example detect_features feature_persistence approximate_surface_mesh approximate_polyhedron
                  user_property_maps approximate_to_vertex_count)
    add_test(NAME example_${example}_integer_ply
             COMMAND sh -c "out=$(\"$0\" \"$1\" 3 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q \"x is of type int\""
                     $<TARGET_FILE:${example}> ${PROJECT_SOURCE_DIR}/test/Gaussian_sphere_sampling/data/integer_coordinates.ply)
  endforeach()
endif()

# The command-line tool, installed with the package.
add_executable(gsa gsa/gsa.cpp)
gss_program(gsa)
target_compile_definitions(gsa PRIVATE "GSS_VERSION=\"${PROJECT_VERSION}\"")
install(TARGETS gsa RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
