visorder_library(core SOURCES check.cpp error.cpp json.cpp file_io.cpp PUBLIC_DEPS Threads::Threads)
