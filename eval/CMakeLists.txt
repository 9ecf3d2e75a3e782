# touchdown::eval — the evaluation layer under optimize and identify: a base problem and key
# paths resolved once, values applied through the typed schema, models assembled on a shared
# rotor, batches of simulations run on an Executor (TBB in process), results in input order and
# cached by content. Depends on touchdown::sim; TBB is private (not in any public header).
find_package(TBB REQUIRED)
file(GLOB TOUCHDOWN_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(touchdown_eval ${TOUCHDOWN_EVAL_SOURCES})
add_library(touchdown::eval ALIAS touchdown_eval)
set_target_properties(touchdown_eval PROPERTIES EXPORT_NAME eval OUTPUT_NAME touchdown_eval)
target_include_directories(touchdown_eval PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The code version enters every cache key: results of another build are not reused.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE TOUCHDOWN_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT TOUCHDOWN_GIT_COMMIT)
  set(TOUCHDOWN_GIT_COMMIT "unknown")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/content_key.cc PROPERTIES
  COMPILE_DEFINITIONS "TOUCHDOWN_CODE_VERSION=\"touchdown ${PROJECT_VERSION} ${TOUCHDOWN_GIT_COMMIT}\"")
target_link_libraries(touchdown_eval
  PUBLIC touchdown::sim
  PRIVATE TBB::tbb nlohmann_json::nlohmann_json Boost::headers $<BUILD_INTERFACE:touchdown_warnings>)
install(TARGETS touchdown_eval EXPORT touchdownTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
