# The firmware under QEMU (docs/firmware.md): built as an external project with the cross
# toolchain, then run on example scenes with its marks compared to the host's. Skipped (exit
# 77) only when the cross compiler or QEMU is missing; scripts/install-deps.sh installs both.
find_program(BURIN_ARM_GXX arm-none-eabi-g++)
find_program(BURIN_QEMU_ARM qemu-system-arm)
find_program(BURIN_PYTHON3 python3)
set(fw_dir ${CMAKE_BINARY_DIR}/firmware-build)
set(run ${CMAKE_CURRENT_SOURCE_DIR}/run_fw_test.sh)
set(scenes
  default ${PROJECT_SOURCE_DIR}/configs/scenes/default.json
  fig02-barrier ${PROJECT_SOURCE_DIR}/configs/scenes/fig02-barrier.json
  barrier-width-only ${PROJECT_SOURCE_DIR}/configs/scenes/barrier-width-only.json
  barrier-taper ${PROJECT_SOURCE_DIR}/configs/scenes/barrier-taper.json
  choppiness ${PROJECT_SOURCE_DIR}/configs/scenes/choppiness.json
  soft-mask ${PROJECT_SOURCE_DIR}/configs/scenes/soft-mask.json
  critical-points ${PROJECT_SOURCE_DIR}/configs/scenes/critical-points.json
  tone-ramp-50mm ${PROJECT_SOURCE_DIR}/tests/data/firmware/tone-ramp-50mm.json)

if(BURIN_ARM_GXX AND BURIN_QEMU_ARM AND BURIN_PYTHON3)
  include(ExternalProject)
  ExternalProject_Add(burin_firmware
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/firmware
    BINARY_DIR ${fw_dir}
    CMAKE_GENERATOR Ninja
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/firmware/cmake/arm-none-eabi.cmake
               -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}
               -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    BUILD_ALWAYS ON
    INSTALL_COMMAND "")
  add_dependencies(burin_firmware burin)
  set(ready TRUE)
else()
  set(ready FALSE)
endif()

# The G-code co-processor's check: both programs through the simulator (sim/), ink IoU.
add_executable(burin_gcode_ink gcode_ink.cpp)
target_link_libraries(burin_gcode_ink PRIVATE burin::sim)

function(burin_fw_test name)
  if(ready)
    add_test(NAME firmware.${name} COMMAND bash ${run} ${ARGN})
  else()
    add_test(NAME firmware.${name} COMMAND sh -c
      "echo 'arm-none-eabi-g++, qemu-system-arm or python3 missing: scripts/install-deps.sh'; exit 77")
  endif()
  set_tests_properties(firmware.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1500
    ENVIRONMENT "BURIN=$<TARGET_FILE:burin>;GCODE_INK=$<TARGET_FILE:burin_gcode_ink>;FW_DIR=${fw_dir};ROOT=${PROJECT_SOURCE_DIR};WORK=${CMAKE_CURRENT_BINARY_DIR}/work-${name};BURIN_DATA_DIR=${PROJECT_SOURCE_DIR}/configs")
endfunction()

list(LENGTH scenes n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET scenes ${i} name)
  list(GET scenes ${j} file)
  burin_fw_test(same-marks-${name} same-marks ${file})
endforeach()
# The RAM budget (docs/firmware.md, "RAM budget"): the 50 x 50 mm shape on a 50 x 50 grid in
# 256 KiB of RAM, same marks too.
burin_fw_test(ram-budget-square-50mm ram-budget
  ${PROJECT_SOURCE_DIR}/tests/data/firmware/square-50mm.json 262144)
# Any 50 x 50 mm shape at spacing 1.5 mm in 128 KiB with the sizes the job carries (fields as
# decimals or computed by ops), and the default scene in 256.
burin_fw_test(ram-budget-50mm-shapes ram-family 131072 disc-vortex-barrier
  annulus-vortex-spokes square-saddle-gradient star-zigzag square-45 disc-source-barriers
  disc-ops-vortex)
burin_fw_test(ram-budget-default ram-budget ${PROJECT_SOURCE_DIR}/configs/scenes/default.json
  262144)
burin_fw_test(heap-trap heap-trap ${PROJECT_SOURCE_DIR}/configs/scenes/fig02-mask.json)
burin_fw_test(arena-too-big too-big ${PROJECT_SOURCE_DIR}/configs/scenes/illustration-a3.json)
burin_fw_test(damaged-job damaged ${PROJECT_SOURCE_DIR}/configs/scenes/fig02-mask.json)
# The firmware plans passes and writes GRBL lines; drawn ink vs burin gcode.
burin_fw_test(gcode-default-servo gcode ${PROJECT_SOURCE_DIR}/configs/scenes/default.json
  generic-grbl-servo)
burin_fw_test(gcode-default-z-axis gcode ${PROJECT_SOURCE_DIR}/configs/scenes/default.json
  grbl-z-axis)
# A tone shape (docs/tone.md): its passes follow the width on the MCU as on the host.
burin_fw_test(gcode-tone-ramp-servo gcode
  ${PROJECT_SOURCE_DIR}/tests/data/firmware/tone-ramp-50mm.json generic-grbl-servo)
# Pass buffers smaller than the longest mark: the co-processor's status, not a crash.
burin_fw_test(gcode-buffer-too-small gcode-small ${PROJECT_SOURCE_DIR}/configs/scenes/default.json
  generic-grbl-servo)

# The firmware's units reach no host-only header (docs/firmware.md, "Freestanding"), by the
# cross compiler's own header list; and the check itself reports a unit that does.
if(BURIN_ARM_GXX)
  add_test(NAME firmware.freestanding-includes
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-freestanding.sh)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/host_only_unit.cpp
    "#include \"burin/core/engine.hpp\"\n#include \"burin/core/hatch.hpp\"\n")
  add_test(NAME firmware.freestanding-check-catches COMMAND sh -c
    "bash scripts/check-freestanding.sh \"$0\" 2>&1; test $? = 1"
    ${CMAKE_CURRENT_BINARY_DIR}/host_only_unit.cpp)
  set_tests_properties(firmware.freestanding-check-catches PROPERTIES
    PASS_REGULAR_EXPRESSION "host_only_unit.cpp reaches a host-only header:.*burin/core/hatch.hpp")
  set_tests_properties(firmware.freestanding-includes firmware.freestanding-check-catches
    PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
