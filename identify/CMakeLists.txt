# touchdown::identify — parameter identification from drop-test data (Ceres). Ceres, TBB and the
# Boost interpolators are private: the public headers carry only the standard library and Eigen.
find_package(Ceres REQUIRED)
file(GLOB TOUCHDOWN_IDENTIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(touchdown_identify ${TOUCHDOWN_IDENTIFY_SOURCES})
add_library(touchdown::identify ALIAS touchdown_identify)
set_target_properties(touchdown_identify PROPERTIES EXPORT_NAME identify
                                                    OUTPUT_NAME touchdown_identify)
target_include_directories(touchdown_identify PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(touchdown_identify
  PUBLIC touchdown::eval touchdown::sim
  PRIVATE Ceres::ceres yaml-cpp
          nlohmann_json::nlohmann_json Boost::headers $<BUILD_INTERFACE:touchdown_warnings>)
install(TARGETS touchdown_identify EXPORT touchdownTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
