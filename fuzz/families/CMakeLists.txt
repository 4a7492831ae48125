# The mesh families (fuzz/families): lib/-only families here; the TetGen-based parts in tetgen/,
# the OpenMesh-based surfaces in openmesh/, and the families that need both in nonconvex/, each
# compiled only when the top level found its dependency (VISORDER_WITH_TETGEN,
# VISORDER_WITH_OPENMESH). Families that need them are absent from the registry otherwise.
file(GLOB VISORDER_FAMILY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT VISORDER_FAMILY_SOURCES)
  add_library(visorder_families INTERFACE)
  target_link_libraries(visorder_families INTERFACE visorder::mesh)
  return()
endif()
set(_tetgen_sources "")
set(_openmesh_sources "")
if(VISORDER_WITH_TETGEN)
  file(GLOB _tetgen_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tetgen/*.cpp)
endif()
if(VISORDER_WITH_OPENMESH)
  file(GLOB _openmesh_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openmesh/*.cpp)
  if(VISORDER_WITH_TETGEN)
    file(GLOB _both_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nonconvex/*.cpp)
    list(APPEND _openmesh_sources ${_both_sources})
  endif()
endif()
add_library(visorder_families STATIC ${VISORDER_FAMILY_SOURCES} ${_tetgen_sources}
            ${_openmesh_sources})
target_include_directories(visorder_families PUBLIC ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(visorder_families PUBLIC visorder::mesh visorder::view)
visorder_target_warnings(visorder_families)
if(VISORDER_WITH_TETGEN)
  # TetGen ships no CMake config: its header needs TETLIBRARY for the library interface.
  target_compile_definitions(visorder_families PUBLIC VISORDER_HAVE_TETGEN)
  target_compile_definitions(visorder_families PRIVATE TETLIBRARY)
  target_include_directories(visorder_families SYSTEM PRIVATE ${VISORDER_TETGEN_INCLUDE})
  target_link_libraries(visorder_families PRIVATE ${VISORDER_TETGEN_LIB})
endif()
if(VISORDER_WITH_OPENMESH)
  target_compile_definitions(visorder_families PUBLIC VISORDER_HAVE_OPENMESH)
  target_link_libraries(visorder_families PRIVATE OpenMeshCore)
  # OpenMesh's headers warn -Wmaybe-uninitialized at -O2 (in its own templates): only here.
  set_source_files_properties(${_openmesh_sources} PROPERTIES
                              COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()
