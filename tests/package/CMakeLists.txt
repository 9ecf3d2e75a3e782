# A tiny outside project: checks that the installed package is usable with find_package.
cmake_minimum_required(VERSION 3.22)
project(touchdown_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(touchdown REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE touchdown::sim touchdown::optimize)
