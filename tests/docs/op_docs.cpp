// Prints docs/operations.md's generated field tables from the op registry
// (burin/core/op_schema.hpp); scripts/gen-op-docs.sh puts them between the doc's markers.
#include <iostream>

#include "burin/core/op_schema.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

int main() {
  std::cout << burin::core::ops::op_fields_markdown();
  return 0;
}
