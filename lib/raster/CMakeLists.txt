visorder_library(raster SOURCES pixel_grid.cpp coverage.cpp abuffer.cpp
                 PUBLIC_DEPS visorder::view visorder::predicates)
