cmake_minimum_required(VERSION 3.22)
project(consumer CXX)
# A downstream project of the installed visorder package (tests/install/run.sh).
find_package(visorder REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE visorder::visorder)
