file(GLOB TOUCHDOWN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER TOUCHDOWN_CLI_SOURCES EXCLUDE REGEX "/report_(data|html)\\.cc$")
add_executable(touchdown ${TOUCHDOWN_CLI_SOURCES})
target_include_directories(touchdown PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(touchdown PRIVATE touchdown::sim touchdown::optimize touchdown::identify CLI11::CLI11
                                        nlohmann_json::nlohmann_json
                                        touchdown_report touchdown_warnings)
install(TARGETS touchdown RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---- `touchdown report`: reading output directories, decimation, the HTML page, and plotly.js
# from the npm registry (pinned in report/package-lock.json), installed into the build tree and
# embedded as a generated source, so the executable needs no file at run time.
find_program(TOUCHDOWN_NPM npm REQUIRED)
find_program(TOUCHDOWN_NODE NAMES node nodejs REQUIRED)
set(TOUCHDOWN_NPM_DIR ${CMAKE_BINARY_DIR}/npm)
set(TOUCHDOWN_PLOTLY_DIR ${TOUCHDOWN_NPM_DIR}/node_modules/plotly.js-dist-min)
set(TOUCHDOWN_REPORT_ASSETS ${PROJECT_SOURCE_DIR}/report)
add_custom_command(
  OUTPUT ${TOUCHDOWN_PLOTLY_DIR}/plotly.min.js ${TOUCHDOWN_PLOTLY_DIR}/package.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TOUCHDOWN_NPM_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${TOUCHDOWN_REPORT_ASSETS}/package.json
          ${TOUCHDOWN_REPORT_ASSETS}/package-lock.json ${TOUCHDOWN_NPM_DIR}/
  COMMAND ${TOUCHDOWN_NPM} ci --prefix ${TOUCHDOWN_NPM_DIR} --prefer-offline --no-audit --no-fund
          --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${TOUCHDOWN_PLOTLY_DIR}/plotly.min.js
  DEPENDS ${TOUCHDOWN_REPORT_ASSETS}/package.json ${TOUCHDOWN_REPORT_ASSETS}/package-lock.json
  COMMENT "npm ci: plotly.js-dist-min for touchdown report"
  VERBATIM)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_plotly_js.cc
  COMMAND ${TOUCHDOWN_NODE} ${TOUCHDOWN_REPORT_ASSETS}/embed.js ${TOUCHDOWN_PLOTLY_DIR}/plotly.min.js
          ${TOUCHDOWN_PLOTLY_DIR}/package.json ${CMAKE_CURRENT_BINARY_DIR}/report_plotly_js.cc
  DEPENDS ${TOUCHDOWN_PLOTLY_DIR}/plotly.min.js ${TOUCHDOWN_PLOTLY_DIR}/package.json
          ${TOUCHDOWN_REPORT_ASSETS}/embed.js
  COMMENT "Embedding plotly.min.js into report_plotly_js.cc"
  VERBATIM)
add_library(touchdown_report STATIC ${CMAKE_CURRENT_SOURCE_DIR}/report_data.cc
                                    ${CMAKE_CURRENT_SOURCE_DIR}/report_html.cc
                                    ${CMAKE_CURRENT_BINARY_DIR}/report_plotly_js.cc)
target_include_directories(touchdown_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(touchdown_report PUBLIC touchdown::sim nlohmann_json::nlohmann_json
                                       PRIVATE touchdown_warnings)
