# One GoogleTest executable per module (tests mirror the sources), discovered by ctest.
include(GoogleTest)

# burin_test_suite(NAME DIR LIBS...): every DIR/*.cpp into one executable test_NAME.
function(burin_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main burin_warnings)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE
    BURIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BURIN_BINARY_DIR="${PROJECT_BINARY_DIR}"
    BURIN_EXE="$<TARGET_FILE:burin>")
  add_dependencies(test_${name} burin)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES TIMEOUT 300)
endfunction()

# Fixed-capacity containers of base/ against the standard ones (tests/base).
burin_test_suite(base base burin::base)
# CGAL: the exact point-in-mask test of the property tests (tests/core/exact_mask.cpp).
burin_test_suite(core core burin::core nlohmann_json::nlohmann_json CGAL::CGAL JPEG::JPEG)
# White-box tests of engine internals (tests/core/test_engine_occupancy.cpp).
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
burin_test_suite(gcode gcode burin::gcode burin::core)
# The golden-image test makes its input with the writers (burin::gcode); the rest of the suite
# and the simulator itself need nothing of the planner.
burin_test_suite(sim sim burin::sim burin::gcode)
target_link_libraries(test_sim PRIVATE PkgConfig::CAIRO)  # reads PNGs back (test_png_writer.cpp)
# Streamers against fake devices and the simulator: nothing of core or the planner.
burin_test_suite(plotter plotter burin::plotter burin::sim burin::gcode util)
burin_test_suite(machine machine burin::machine)
burin_test_suite(cli cli burin::core nlohmann_json::nlohmann_json)

# The thread suite, for ThreadSanitizer (preset "tsan", scripts/sanitizers.sh): every test file
# of sim and plotter that needs nothing of core, the planner or the burin executable — the
# emulator's device thread, the GRBL and HP-GL streamers over ptys, ports and journals — in
# one executable, so that the TSan build compiles none of core (CGAL, Eigen).
if(BURIN_TSAN)
  file(GLOB candidates CONFIGURE_DEPENDS sim/*.cpp plotter/*.cpp)
  set(thread_sources)
  set(host_only_regex "burin/(core|gcode)/|run_burin|e2e_support|BURIN_EXE")
  foreach(f IN LISTS candidates)
    # The file and the test headers beside it that it includes (support headers may reach core).
    get_filename_component(dir ${f} DIRECTORY)
    file(STRINGS ${f} local_includes REGEX "^#include \"[a-z_]+\\.hpp\"")
    set(texts ${f})
    foreach(line IN LISTS local_includes)
      string(REGEX REPLACE "^#include \"([a-z_]+\\.hpp)\".*" "\\1" header "${line}")
      if(EXISTS ${dir}/${header})
        list(APPEND texts ${dir}/${header})
      endif()
    endforeach()
    set(host_only FALSE)
    foreach(text IN LISTS texts)
      file(STRINGS ${text} hits REGEX "${host_only_regex}")
      if(hits)
        set(host_only TRUE)
      endif()
    endforeach()
    if(NOT host_only)
      list(APPEND thread_sources ${f})
    endif()
  endforeach()
  add_executable(test_threads ${thread_sources})
  target_link_libraries(test_threads PRIVATE burin::plotter burin::sim util PkgConfig::CAIRO
    GTest::gtest GTest::gtest_main burin_warnings)
  target_include_directories(test_threads PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_threads PRIVATE BURIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BURIN_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()

# docs/operations.md's field tables are the op registry's (scripts/gen-op-docs.sh writes them).
add_executable(burin_op_docs docs/op_docs.cpp)
target_link_libraries(burin_op_docs PRIVATE burin::core burin_warnings)
add_test(NAME docs.op-fields
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/gen-op-docs.sh --check $<TARGET_FILE:burin_op_docs>)
# The check itself: a copy of the doc with one field row dropped must be reported stale.
add_test(NAME docs.op-fields-stale-is-caught COMMAND sh -c
  "sed '/^| `radius` /d' docs/operations.md > \"$0\" && BURIN_OP_DOC=\"$0\" bash scripts/gen-op-docs.sh --check \"$1\" 2>&1; test $? = 1"
  ${CMAKE_CURRENT_BINARY_DIR}/operations-stale.md $<TARGET_FILE:burin_op_docs>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.op-fields-stale-is-caught PROPERTIES
  PASS_REGULAR_EXPRESSION "operations-stale.md is stale")

if(BURIN_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(BURIN_FUZZ)
  add_subdirectory(fuzz)
endif()

# The Inkscape extension (inkscape/) with the real Inkscape and its inkex (tests/inkscape/): a
# Python unittest whose failure fails ctest. Debian's python3 (the one with python3-lxml) runs it.
find_program(BURIN_INKSCAPE inkscape)
find_program(BURIN_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
# A host written from the EBB reference alone, byte for byte against `burin sim` (docs/ebb.md).
if(BURIN_SYSTEM_PYTHON)
  add_test(NAME ebb_third_party_host
    COMMAND ${BURIN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sim/ebb_third_party_host.py
            $<TARGET_FILE:burin>)
  set_tests_properties(ebb_third_party_host PROPERTIES TIMEOUT 60)
endif()
if(BURIN_INKSCAPE AND BURIN_SYSTEM_PYTHON)
  execute_process(COMMAND ${BURIN_INKSCAPE} --system-data-directory
    OUTPUT_VARIABLE inkscape_data OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  add_test(NAME inkscape_extension
    COMMAND ${BURIN_SYSTEM_PYTHON} -m unittest -v test_extension test_what_plot_draws
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/inkscape)
  set_tests_properties(inkscape_extension PROPERTIES TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=${inkscape_data}/extensions:${PROJECT_SOURCE_DIR}/inkscape;INKSCAPE_EXTENSIONS=${inkscape_data}/extensions;INKSCAPE=${BURIN_INKSCAPE};BURIN_EXE=$<TARGET_FILE:burin>;PYTHONDONTWRITEBYTECODE=1;DISPLAY=;WAYLAND_DISPLAY=")
  # Auto mode end to end (docs/any-drawing.md, "Measured"): each Inkscape-written drawing
  # rendered by Inkscape and plotted on the simulator, one test each so they run in parallel.
  file(GLOB anydrawings CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/anydrawing/*.svg)
  foreach(drawing ${anydrawings})
    get_filename_component(stem ${drawing} NAME_WE)
    add_test(NAME anydrawing.${stem}
      COMMAND ${BURIN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/anydrawing/check_any_drawing.py
              $<TARGET_FILE:burin> ${drawing})
    set_tests_properties(anydrawing.${stem} PROPERTIES LABELS anydrawing TIMEOUT 300
      ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=")
    # The extension's Hatch effect on the same drawing against what burin plot draws.
    add_test(NAME anydrawing.${stem}.hatch-effect
      COMMAND ${BURIN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/anydrawing/check_hatch_effect.py
              $<TARGET_FILE:burin> ${drawing})
    set_tests_properties(anydrawing.${stem}.hatch-effect PROPERTIES LABELS anydrawing
      TIMEOUT 300 ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=")
  endforeach()
  # The extension in Inkscape's own window: Extensions > burin > Plot driven by key presses.
  find_program(BURIN_XVFB Xvfb)
  find_program(BURIN_XDOTOOL xdotool)
  if(BURIN_XVFB AND BURIN_XDOTOOL)
    add_test(NAME inkscape_gui
      COMMAND ${BURIN_SYSTEM_PYTHON} -m unittest -v test_gui
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/inkscape)
    set_tests_properties(inkscape_gui PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE ENVIRONMENT
      "PYTHONPATH=${inkscape_data}/extensions:${PROJECT_SOURCE_DIR}/inkscape;INKSCAPE=${BURIN_INKSCAPE};BURIN_EXE=$<TARGET_FILE:burin>;PYTHONDONTWRITEBYTECODE=1")
  else()
    message(WARNING "Xvfb or xdotool missing: the extension's GUI test is skipped "
      "(scripts/install-deps.sh installs them)")
  endif()
else()
  message(WARNING "inkscape or /usr/bin/python3 missing: the Inkscape extension is not tested "
    "(scripts/install-deps.sh installs them)")
endif()
# The installed tree as a user meets it: cmake --install into a DESTDIR, then the installed burin
# plots the installed default scene and the installed extension hatches (tests/install).
add_test(NAME install_tree COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install_tree.sh
  ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_tree PROPERTIES TIMEOUT 600)
# burin doctor against USB boards that look plugged in: a fake sysfs and /dev in a private mount
# namespace (tests/cli/doctor_usb_ports.py); as root only, skipped (77) where unshare is refused.
if(BURIN_SYSTEM_PYTHON)
  add_test(NAME doctor_usb_ports
    COMMAND ${BURIN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/doctor_usb_ports.py
            $<TARGET_FILE:burin> ${PROJECT_SOURCE_DIR})
  set_tests_properties(doctor_usb_ports PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endif()
# The battery of bad inputs and faults (scripts/fault-battery.sh, about 2 min): every case must be
# refused naming its place, or done right; no data loss, hang or silent wrong output. It makes
# device nodes with mknod, so it runs only as root.
add_test(NAME fault_battery COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fault-battery.sh
  $<TARGET_FILE:burin>)
set_tests_properties(fault_battery PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
add_subdirectory(firmware)
