file(GLOB TOUCHDOWN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(touchdown ${TOUCHDOWN_CLI_SOURCES})
target_include_directories(touchdown PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(touchdown PRIVATE touchdown::sim CLI11::CLI11 nlohmann_json::nlohmann_json
                                        touchdown_warnings)
install(TARGETS touchdown RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
