# touchdown::optimize — sweeps, sensitivity studies and NLopt design optimization on the
# simulator (depends on touchdown::sim only).
find_package(NLopt REQUIRED)
find_package(TBB REQUIRED)
file(GLOB TOUCHDOWN_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(touchdown_optimize ${TOUCHDOWN_OPTIMIZE_SOURCES})
add_library(touchdown::optimize ALIAS touchdown_optimize)
set_target_properties(touchdown_optimize PROPERTIES EXPORT_NAME optimize
                                                    OUTPUT_NAME touchdown_optimize)
target_include_directories(touchdown_optimize PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The code version enters every cache key of a study: results of another build are not reused.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE TOUCHDOWN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT TOUCHDOWN_GIT_COMMIT)
  set(TOUCHDOWN_GIT_COMMIT "unknown")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/evaluator.cc PROPERTIES
  COMPILE_DEFINITIONS "TOUCHDOWN_CODE_VERSION=\"touchdown ${PROJECT_VERSION} ${TOUCHDOWN_GIT_COMMIT}\"")
target_link_libraries(touchdown_optimize
  PUBLIC touchdown::sim
  PRIVATE NLopt::nlopt TBB::tbb yaml-cpp nlohmann_json::nlohmann_json Boost::headers
          $<BUILD_INTERFACE:touchdown_warnings>)
install(TARGETS touchdown_optimize EXPORT touchdownTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
