/* Reset and fault vectors for the Cortex-M4F of mps2-an386. The reset handler turns the FPU on
 * before any floating-point instruction can run, copies .data, clears .bss, paints the stack (so
 * the high-water mark can be read at the end) and calls main(). */
#include <stdint.h>

#include "board.h"

extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _sstack[], _estack[];
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);
int main(void);

void reset_handler(void);
static void hard_fault_handler(void) {
  board_trap(2, "hard fault");
}
static void other_handler(void) {
  board_trap(2, "unexpected exception");
}

__attribute__((section(".vectors"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))_estack,
    reset_handler,
    other_handler,
    hard_fault_handler,
    other_handler,
    other_handler,
    other_handler,
    0,
    0,
    0,
    0,
    other_handler,
    other_handler,
    0,
    other_handler,
    other_handler,
};

__attribute__((naked, noreturn)) void reset_handler(void) {
  /* CPACR: full access to CP10 and CP11 (the FPU), then barriers so it takes effect. */
  __asm volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b board_start\n");
}

__attribute__((noreturn, used)) void board_start(void) {
  for (uint32_t *s = _sidata, *d = _sdata; d < _edata;) *d++ = *s++;
  for (uint32_t* d = _sbss; d < _ebss;) *d++ = 0;
  /* Paint the stack below this frame (a margin for it) with a pattern. */
  uint32_t* sp;
  __asm volatile("mov %0, sp" : "=r"(sp));
  for (uint32_t* p = _sstack; p < sp - 16;) *p++ = BOARD_STACK_PAINT;
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();
  board_exit(main());
}

uint32_t board_stack_high_water(void) {
  const uint32_t* p = _sstack;
  while (p < _estack && *p == BOARD_STACK_PAINT) ++p;
  return (uint32_t)((const char*)_estack - (const char*)p);
}

uint32_t board_static_bytes(void) {
  return (uint32_t)((const char*)_ebss - (const char*)_sdata);
}
