cmake_minimum_required(VERSION 3.25)
project(burin VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BURIN_WERROR "Treat warnings as errors" OFF)
option(BURIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BURIN_TSAN "Build with ThreadSanitizer (the thread suite, tests/CMakeLists.txt)" OFF)
option(BURIN_TESTS "Build the test suites" ON)
option(BURIN_BENCHMARKS "Build the Google Benchmark targets" ON)
option(BURIN_FUZZ "Build libFuzzer targets (needs clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings for burin's own targets; third-party headers come in as SYSTEM includes.
add_library(burin_warnings INTERFACE)
target_compile_options(burin_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${BURIN_WERROR}>:-Werror>
  # GCC 12 reports std::string concatenation at -O3 as overlapping memcpy (GCC bug 105651).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(BURIN_SANITIZE)
  # vptr is off: CGAL's In_place_list downcasts list nodes to their derived face/vertex types,
  # which UBSan's vptr check reports although the objects are of those types.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BURIN_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
find_package(JPEG REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)

add_subdirectory(base)
add_subdirectory(machine)
add_subdirectory(core)
add_subdirectory(gcode)
add_subdirectory(plotter)
add_subdirectory(sim)
add_subdirectory(cli)
include(cmake/packaging.cmake)

if(BURIN_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
