// operator new and delete trap like malloc (heap_trap.c): no C++ heap either.
#include <cstddef>
#include <new>

#include "board.h"

void* operator new(std::size_t) {
  board_trap(1, "operator new");
}
void* operator new[](std::size_t) {
  board_trap(1, "operator new[]");
}
void operator delete(void*) noexcept {
  board_trap(1, "operator delete");
}
void operator delete[](void*) noexcept {
  board_trap(1, "operator delete[]");
}
void operator delete(void*, std::size_t) noexcept {
  board_trap(1, "operator delete");
}
void operator delete[](void*, std::size_t) noexcept {
  board_trap(1, "operator delete[]");
}
