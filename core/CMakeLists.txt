# touchdown::core: the utilities every library and the CLI read and report with (error tiers,
# strict YAML reading, numbers as text, "did you mean", --set overrides, the CSV reader).
file(GLOB_RECURSE TOUCHDOWN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(touchdown_core ${TOUCHDOWN_CORE_SOURCES})
add_library(touchdown::core ALIAS touchdown_core)
set_target_properties(touchdown_core PROPERTIES EXPORT_NAME core OUTPUT_NAME touchdown_core)
target_include_directories(touchdown_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(touchdown_core PRIVATE yaml-cpp $<BUILD_INTERFACE:touchdown_warnings>)
install(TARGETS touchdown_core EXPORT touchdownTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
