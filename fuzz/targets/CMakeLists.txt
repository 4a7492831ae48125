# fuzz/targets: libFuzzer targets, one per reader plus the mesh -> topology -> sorter pipeline
# (docs/fuzzing.md). Built only in a fuzzing configuration:
#  - local: -DVISORDER_LIBFUZZER=ON with clang (VisorderFlags.cmake adds ASan + UBSan to
#    everything); the engine is linked into the targets alone, the libraries get coverage
#    instrumentation without the engine (-fsanitize=fuzzer-no-link);
#  - OSS-Fuzz: -DVISORDER_FUZZ_ENGINE="$LIB_FUZZING_ENGINE", with the sanitizer and coverage
#    flags coming from $CFLAGS/$CXXFLAGS (fuzz/oss-fuzz/build.sh).
set(VISORDER_FUZZ_ENGINE "" CACHE STRING
    "Link flags of the fuzzing engine (OSS-Fuzz: $LIB_FUZZING_ENGINE); empty: -fsanitize=fuzzer")
if(NOT VISORDER_LIBFUZZER AND NOT VISORDER_FUZZ_ENGINE)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "visorder: the libFuzzer targets need clang (CXX=clang++-14)")
endif()

# Coverage instrumentation for the code under test, without libFuzzer's main, in the local
# configuration; on OSS-Fuzz $CXXFLAGS carry the engine's own instrumentation.
if(NOT VISORDER_FUZZ_ENGINE)
  foreach(lib visorder_core visorder_predicates visorder_mesh visorder_view visorder_raster
          visorder_sort)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endif()

add_custom_target(visorder_fuzzers)

# visorder_fuzzer(NAME DEPS ...): NAME.cpp -> executable NAME, linked with the engine (a flag
# such as -fsanitize=fuzzer, or the path of an engine library such as AFL's driver).
function(visorder_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  visorder_target_warnings(${name})
  if(VISORDER_FUZZ_ENGINE)
    separate_arguments(_engine UNIX_COMMAND "${VISORDER_FUZZ_ENGINE}")
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} ${_engine})
  else()
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} -fsanitize=fuzzer)
  endif()
  add_dependencies(visorder_fuzzers ${name})
endfunction()

visorder_fuzzer(fuzz_vtk DEPS visorder::mesh)
visorder_fuzzer(fuzz_ucd DEPS visorder::mesh)
visorder_fuzzer(fuzz_tetgen DEPS visorder::mesh)
if(TARGET visorder_sort)
  visorder_fuzzer(fuzz_mesh_sort DEPS visorder::sort)
endif()
