# tests/apps: end-to-end tests that run the built `visorder` binary (exit codes, text, JSON,
# written files) and in-process unit tests of the command line's reusable pieces (order files,
# argument parsing), linked from the visorder_cli object library.
if(NOT TARGET visorder OR NOT TARGET visorder_cli)
  return()
endif()
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_apps ${_src})
target_link_libraries(test_apps PRIVATE visorder_testing visorder_cli)
target_compile_definitions(test_apps PRIVATE VISORDER_BIN="$<TARGET_FILE:visorder>")
add_dependencies(test_apps visorder)
visorder_target_warnings(test_apps)
gtest_discover_tests(test_apps DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS apps ENVIRONMENT "VISORDER_TEST=1")
