/* Every way into a heap ends the run: the engine promises to allocate nothing, and on this
 * target that promise is checked, not assumed. Defining these here keeps newlib's allocator
 * out of the link altogether. */
#include <stddef.h>

#include "board.h"

struct _reent;

void* malloc(size_t n) {
  (void)n;
  board_trap(1, "malloc");
}
void* calloc(size_t n, size_t m) {
  (void)n;
  (void)m;
  board_trap(1, "calloc");
}
void* realloc(void* p, size_t n) {
  (void)p;
  (void)n;
  board_trap(1, "realloc");
}
void free(void* p) {
  (void)p;
  board_trap(1, "free");
}
void* _malloc_r(struct _reent* r, size_t n) {
  (void)r;
  (void)n;
  board_trap(1, "_malloc_r");
}
void* _calloc_r(struct _reent* r, size_t n, size_t m) {
  (void)r;
  (void)n;
  (void)m;
  board_trap(1, "_calloc_r");
}
void* _realloc_r(struct _reent* r, void* p, size_t n) {
  (void)r;
  (void)p;
  (void)n;
  board_trap(1, "_realloc_r");
}
void _free_r(struct _reent* r, void* p) {
  (void)r;
  (void)p;
  board_trap(1, "_free_r");
}
void* _sbrk(ptrdiff_t n) {
  (void)n;
  board_trap(1, "_sbrk");
}
