# fuzz/: mesh families (used by tests, benchmarks and campaigns), campaigns, libFuzzer targets.
add_subdirectory(families)
foreach(sub campaign targets stability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
