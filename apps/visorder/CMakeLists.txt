# The visorder command line. Every *.cpp but main.cpp goes into the object library visorder_cli
# (commands register themselves, so each new command is one more file); the executable is
# main.cpp on top. tests/apps links visorder_cli too, to unit-test the reusable pieces (order
# files, argument parsing, --view resolution) in-process.
file(GLOB VISORDER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM VISORDER_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(NOT VISORDER_APP_SOURCES)
  return()
endif()
add_library(visorder_cli OBJECT ${VISORDER_APP_SOURCES})
target_include_directories(visorder_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visorder_cli PUBLIC visorder::visorder visorder_families)
target_link_libraries(visorder_cli PUBLIC $<TARGET_NAME_IF_EXISTS:visorder_campaign>)
target_compile_definitions(visorder_cli PRIVATE VISORDER_VERSION="${PROJECT_VERSION}")
if(VISORDER_WITH_PNG)
  # For image output (render, oracle) once those commands exist.
  target_link_libraries(visorder_cli PUBLIC PNG::PNG)
  target_compile_definitions(visorder_cli PUBLIC VISORDER_WITH_PNG=1)
endif()
if(TARGET visorder_oracle)
  target_link_libraries(visorder_cli PUBLIC visorder_oracle)
  target_compile_definitions(visorder_cli PUBLIC VISORDER_WITH_ORACLE=1)
endif()
target_link_libraries(visorder_cli PUBLIC $<TARGET_NAME_IF_EXISTS:visorder_stability>)
visorder_target_warnings(visorder_cli)

add_executable(visorder ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(visorder PRIVATE visorder_cli)
visorder_target_warnings(visorder)
install(TARGETS visorder RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
