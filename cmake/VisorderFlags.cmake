# Compiler flags shared by every visorder target.
#
# Exactness: the inline float filters of lib/predicates are derived for IEEE double arithmetic with
# round-to-nearest and no contraction, and they are inlined into every translation unit, so
# -ffp-contract=off applies to the whole tree. -ffast-math is never allowed.
add_compile_options(-ffp-contract=off -fno-fast-math)
if(CMAKE_CXX_FLAGS MATCHES "fast-math" OR CMAKE_CXX_FLAGS MATCHES "Ofast")
  message(FATAL_ERROR "visorder must not be built with -ffast-math / -Ofast")
endif()

set(VISORDER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough)
if(VISORDER_WERROR)
  list(APPEND VISORDER_WARNINGS -Werror)
endif()

if(VISORDER_SANITIZE OR VISORDER_LIBFUZZER)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# visorder_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One static library per lib/ folder, aliased visorder::NAME, installed and exported. Headers
# are included as "folder/header.h" relative to lib/ (installed under include/visorder/).
function(visorder_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(visorder_${name} STATIC ${ARG_SOURCES})
  add_library(visorder::${name} ALIAS visorder_${name})
  set_target_properties(visorder_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME visorder_${name})
  target_include_directories(visorder_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/visorder>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(visorder_${name} PRIVATE ${VISORDER_WARNINGS})
  target_compile_features(visorder_${name} PUBLIC cxx_std_20)
  if(ARG_PUBLIC_DEPS)
    target_link_libraries(visorder_${name} PUBLIC ${ARG_PUBLIC_DEPS})
  endif()
  if(ARG_PRIVATE_DEPS)
    target_link_libraries(visorder_${name} PRIVATE ${ARG_PRIVATE_DEPS})
  endif()
  install(TARGETS visorder_${name} EXPORT visorderTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(GLOB _headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h)
  file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(h ${_headers})
    get_filename_component(_dir ${h} DIRECTORY)
    install(FILES ${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/visorder/${_rel}/${_dir})
  endforeach()
endfunction()

# visorder_target_warnings(TARGET): the project warnings for non-library targets.
function(visorder_target_warnings target)
  target_compile_options(${target} PRIVATE ${VISORDER_WARNINGS})
endfunction()
