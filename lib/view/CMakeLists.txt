visorder_library(view SOURCES view.cpp PUBLIC_DEPS visorder::core visorder::predicates)
