# The burin executable: sub-commands (CLI11), progress bars, exit codes, wiring of the modules.
file(GLOB BURIN_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(burin ${BURIN_CLI_SOURCES})
target_link_libraries(burin PRIVATE burin::core burin::gcode burin::plotter burin::sim
  CLI11::CLI11 nlohmann_json::nlohmann_json burin_warnings)
install(TARGETS burin RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION share/burin)
