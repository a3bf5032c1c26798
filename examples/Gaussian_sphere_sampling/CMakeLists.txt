# Each example is also run by the test suite on one of CGAL's real meshes.
foreach(example detect_features feature_persistence)
  add_executable(${example} ${example}.cpp)
  gss_program(${example})
endforeach()

if(GSS_BUILD_TESTS)
  add_test(NAME example_detect_features
           COMMAND detect_features ${GSS_DATA_DIR}/fandisk.off 3 1)
  set_tests_properties(example_detect_features PROPERTIES
    PASS_REGULAR_EXPRESSION "feature edges: [1-9][0-9]*")
  add_test(NAME example_feature_persistence
           COMMAND feature_persistence ${GSS_DATA_DIR}/triceratops.off 3 50)
  set_tests_properties(example_feature_persistence PROPERTIES
    PASS_REGULAR_EXPRESSION "persistent edges: [1-9][0-9]*")
endif()
