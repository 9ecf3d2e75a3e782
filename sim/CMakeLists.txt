# Sources by concern: src/format (problem files), src/model (rotor FE model and assembly),
# src/analysis (modes, statics), src/laws (contact and AMB laws), src/elements (the force element
# of each component kind, docs/elements.md), src/dynamics (the drop: right-hand side, integrator,
# simulator), src/output (metrics, summary, sinks).
file(GLOB_RECURSE TOUCHDOWN_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(touchdown_sim ${TOUCHDOWN_SIM_SOURCES})
add_library(touchdown::sim ALIAS touchdown_sim)
set_target_properties(touchdown_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME touchdown_sim)
target_include_directories(touchdown_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(touchdown_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(touchdown_sim
  PUBLIC touchdown::core Eigen3::Eigen
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json Boost::headers $<BUILD_INTERFACE:touchdown_warnings>)
install(TARGETS touchdown_sim EXPORT touchdownTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
