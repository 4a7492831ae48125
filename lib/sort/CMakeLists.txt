file(GLOB VISORDER_SORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
visorder_library(sort SOURCES ${VISORDER_SORT_SOURCES}
                 PUBLIC_DEPS visorder::raster visorder::mesh visorder::view)
