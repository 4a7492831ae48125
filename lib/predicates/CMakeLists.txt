visorder_library(predicates SOURCES predicates.cpp exact_cgal.cpp
                 PUBLIC_DEPS visorder::core PRIVATE_DEPS ${VISORDER_GMP})
# The one CGAL translation unit of lib/: CGAL headers, rounding-mode-safe code generation.
target_include_directories(visorder_predicates PRIVATE ${VISORDER_CGAL_INCLUDE})
set_source_files_properties(exact_cgal.cpp PROPERTIES COMPILE_OPTIONS "-frounding-math;-Wno-old-style-cast;-Wno-shadow;-Wno-pedantic")
