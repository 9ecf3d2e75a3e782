find_package(benchmark REQUIRED)
file(GLOB TOUCHDOWN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
if(TOUCHDOWN_BENCH_SOURCES)
  add_executable(touchdown_bench ${TOUCHDOWN_BENCH_SOURCES})
  target_link_libraries(touchdown_bench PRIVATE touchdown::sim touchdown::optimize benchmark::benchmark_main touchdown_warnings)
  target_compile_definitions(touchdown_bench PRIVATE TOUCHDOWN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Quasi-static placement of the seed ring's whip band (docs/study-seed.md, test 3b).
add_executable(seed_band_statics seed_band_statics.cc)
target_link_libraries(seed_band_statics PRIVATE touchdown::sim touchdown_warnings)
