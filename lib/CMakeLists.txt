# lib/: the core. Depends on the C++ standard library only, except lib/predicates/exact_cgal.cpp,
# whose exact fallbacks use CGAL's Mpzf number type (GMP).
add_subdirectory(core)
add_subdirectory(predicates)
add_subdirectory(mesh)
add_subdirectory(view)
foreach(sub raster sort render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

# visorder::visorder: everything in lib/, for find_package(visorder) consumers.
add_library(visorder_all INTERFACE)
add_library(visorder::visorder ALIAS visorder_all)
set_target_properties(visorder_all PROPERTIES EXPORT_NAME visorder)
foreach(t core predicates mesh view raster sort render)
  if(TARGET visorder_${t})
    target_link_libraries(visorder_all INTERFACE visorder_${t})
  endif()
endforeach()
install(TARGETS visorder_all EXPORT visorderTargets)
install(FILES visorder.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/visorder)
