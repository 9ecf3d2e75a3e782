# A tiny outside project: checks that the installed package is usable with find_package.
cmake_minimum_required(VERSION 3.22)
project(touchdown_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(touchdown REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE touchdown::sim touchdown::optimize)
# The C++ examples of README.md and docs/ (extracted by tests/docs/doc_examples.py), one
# executable each, linked against every library of the package.
set(SNIPPET_DIR "" CACHE PATH "directory of extracted documentation snippets")
if(SNIPPET_DIR)
  file(GLOB SNIPPETS ${SNIPPET_DIR}/*.cc)
  foreach(snippet ${SNIPPETS})
    get_filename_component(name ${snippet} NAME_WE)
    add_executable(${name} ${snippet})
    target_link_libraries(${name} PRIVATE touchdown::sim touchdown::optimize touchdown::identify)
  endforeach()
endif()
