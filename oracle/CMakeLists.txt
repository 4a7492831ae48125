# oracle/: the Embree ray-per-pixel oracle (exact coverage and depth order per pixel) and verify
# helpers. Its exact fallbacks are lib/predicates' (CGAL Mpzf there).
set(VISORDER_ORACLE_SOURCES cell_table.cpp cell_clip.cpp cell_clip_general.cpp embree_scene.cpp
    oracle.cpp tet_links.cpp walk.cpp oracle_image.cpp pixel_lists.cpp verify.cpp verification.cpp
    bench_runner.cpp)
add_library(visorder_oracle STATIC ${VISORDER_ORACLE_SOURCES})
target_include_directories(visorder_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(visorder_oracle PUBLIC visorder::mesh visorder::view visorder::render visorder::sort embree
                      PRIVATE ${VISORDER_GMP} Threads::Threads)
visorder_target_warnings(visorder_oracle)

# A throughput driver (not a test: no timing assertions in unit tests).
add_executable(oracle_throughput tools/oracle_throughput.cpp)
target_link_libraries(oracle_throughput PRIVATE visorder_oracle)
visorder_target_warnings(oracle_throughput)
