# The Cortex-M4F firmware for QEMU's mps2-an386, built from the very engine sources the host
# uses (core/src/engine). A project of its own, configured with the cross toolchain:
#   cmake -S firmware -B build-fw -G Ninja -DCMAKE_TOOLCHAIN_FILE=firmware/cmake/arm-none-eabi.cmake
# scripts/mcu.sh does this. The scalar type stays double (software double on the M4, see
# docs/firmware.md for the measurement behind that choice).
cmake_minimum_required(VERSION 3.25)
project(burin_firmware LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

set(BURIN_FW_JOB_BYTES 786432 CACHE STRING "Job buffer (bytes)")
set(BURIN_FW_ARENA_BYTES 3145728 CACHE STRING "Engine arena (bytes)")
set(BURIN_FW_STACK_BYTES 32768 CACHE STRING "Stack (bytes)")

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${ROOT}/core/src/engine/*.cpp)
set(FW_SOURCES src/startup.c src/board.c src/heap_trap.c src/new_trap.cpp src/frames.cpp
  src/gcode_out.cpp src/main.cpp)
set(LD_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2-an386.ld)

function(burin_firmware name)
  add_executable(${name} ${FW_SOURCES} ${ENGINE_SOURCES})
  target_include_directories(${name} PRIVATE ${ROOT}/base/include ${ROOT}/core/include
    ${ROOT}/gcode/include src)
  target_compile_definitions(${name} PRIVATE BURIN_FW_JOB_BYTES=${BURIN_FW_JOB_BYTES}
    BURIN_FW_ARENA_BYTES=${BURIN_FW_ARENA_BYTES} ${ARGN})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wshadow -Wdouble-promotion
    $<$<COMPILE_LANGUAGE:CXX>:-Wno-sign-conversion>)
  target_link_options(${name} PRIVATE -T${LD_SCRIPT} -Wl,--defsym=STACK_BYTES=${BURIN_FW_STACK_BYTES}
    -Wl,-Map=${name}.map --specs=nano.specs)
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${LD_SCRIPT})
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}> > ${name}.size)
endfunction()

burin_firmware(burin_fw)
# The same image with one malloc() at start: the heap trap must end it (tests/firmware).
burin_firmware(burin_fw_heap_selftest BURIN_FW_HEAP_SELFTEST=1)
