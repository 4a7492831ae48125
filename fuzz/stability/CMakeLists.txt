# fuzz/stability: the numerical-stability sweeps behind `visorder stability` and
# tests/fuzz/stability_*_test.cpp (exact vs float-only, against the oracle; the integrator
# against a 50-digit reference). Needs the oracle (Embree).
if(NOT TARGET visorder_oracle)
  message(STATUS "visorder: no oracle, fuzz/stability disabled")
  return()
endif()
file(GLOB VISORDER_STABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(visorder_stability STATIC ${VISORDER_STABILITY_SOURCES})
target_include_directories(visorder_stability PUBLIC ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(visorder_stability PUBLIC visorder_oracle visorder_families visorder::sort
                      visorder::render)
target_compile_definitions(visorder_stability PUBLIC VISORDER_WITH_STABILITY=1)
visorder_target_warnings(visorder_stability)
