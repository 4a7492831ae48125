visorder_library(core SOURCES check.cpp error.cpp json.cpp PUBLIC_DEPS Threads::Threads)
