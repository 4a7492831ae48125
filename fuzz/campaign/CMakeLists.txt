# fuzz/campaign: `visorder fuzz` campaigns (case generation, verification against the oracle,
# cycle checks against the families' ground truth, shrinking, reproducers, results, summaries)
# and the deliberately broken sorters that test it. Needs the oracle (Embree).
if(NOT TARGET visorder_oracle)
  return()
endif()
file(GLOB VISORDER_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(visorder_campaign STATIC ${VISORDER_CAMPAIGN_SOURCES})
target_include_directories(visorder_campaign PUBLIC ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(visorder_campaign PUBLIC visorder_oracle visorder::sort visorder::render
                      visorder_families PRIVATE Threads::Threads)
target_compile_definitions(visorder_campaign PUBLIC VISORDER_WITH_CAMPAIGN=1)
visorder_target_warnings(visorder_campaign)
