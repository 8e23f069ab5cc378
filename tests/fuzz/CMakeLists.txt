# libFuzzer targets: configure with CC=clang-14 CXX=clang++-14 -DBURIN_FUZZ=ON (scripts/fuzz.sh).
# The libraries under test get coverage instrumentation too (fuzzer-no-link), or libFuzzer
# would be searching blind inside them.
foreach(lib burin_core burin_gcode burin_sim)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endforeach()
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE burin::sim burin::gcode burin::core)
endforeach()
