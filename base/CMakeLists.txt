# burin::base — the shared vocabulary of every module: geometry, status description tables,
# the input-error type, whole-file reading and atomic file writing. Header parts the engine uses
# (geometry, text_table) need neither exceptions nor the heap; the .cpp files are host-only.
add_library(burin_base_headers INTERFACE)
add_library(burin::base_headers ALIAS burin_base_headers)
target_include_directories(burin_base_headers INTERFACE include)

file(GLOB BURIN_BASE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(burin_base STATIC ${BURIN_BASE_SOURCES})
add_library(burin::base ALIAS burin_base)
target_link_libraries(burin_base PUBLIC burin_base_headers PRIVATE burin_warnings)
