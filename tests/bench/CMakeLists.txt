# Google Benchmark targets (speed is measured here, in a Release build, never in unit tests).
# Each bench_*.cpp becomes its own executable; scripts/bench.sh builds Release and runs them all.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE burin::core burin::gcode burin::sim burin::plotter
    benchmark::benchmark burin_warnings util)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # test helpers
  target_compile_definitions(${name} PRIVATE BURIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BURIN_EXE="$<TARGET_FILE:burin>")
endforeach()
