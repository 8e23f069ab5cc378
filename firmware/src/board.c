/* CMSDK APB UART and timer registers as QEMU's mps2-an386 models them (ARM DDI 0479). */
#include "board.h"

#define REG(addr) (*(volatile uint32_t*)(addr))

#define UART0 0x40004000u
#define UART_DATA REG(UART0 + 0x00)
#define UART_STATE REG(UART0 + 0x04) /* bit 0 TX full, bit 1 RX full */
#define UART_CTRL REG(UART0 + 0x08)  /* bit 0 TX enable, bit 1 RX enable */
#define UART_BAUDDIV REG(UART0 + 0x10)

#define TIMER0 0x40000000u
#define TIMER_CTRL REG(TIMER0 + 0x00)
#define TIMER_VALUE REG(TIMER0 + 0x04) /* counts down */
#define TIMER_RELOAD REG(TIMER0 + 0x08)

void board_uart_init(void) {
  UART_BAUDDIV = 217; /* 25 MHz / 115200; QEMU only needs >= 16, real hardware the rate */
  UART_CTRL = 3;
}

void board_uart_put(uint8_t byte) {
  while (UART_STATE & 1u) {
  }
  UART_DATA = byte;
}

int board_uart_get(uint32_t timeout_ticks) {
  const uint32_t start = board_timer_ticks();
  while (!(UART_STATE & 2u))
    if (board_timer_ticks() - start > timeout_ticks) return -1;
  return (int)(UART_DATA & 0xffu);
}

void board_timer_start(void) {
  TIMER_CTRL = 0;
  TIMER_RELOAD = 0xffffffffu;
  TIMER_VALUE = 0xffffffffu;
  TIMER_CTRL = 1;
}

uint32_t board_timer_ticks(void) {
  return 0xffffffffu - TIMER_VALUE;
}

void board_exit(int code) {
  /* SYS_EXIT with ADP_Stopped_ApplicationExit (0x20026) or ADP_Stopped_RunTimeErrorUnknown. */
  register uint32_t r0 __asm("r0") = 0x18;
  register uint32_t r1 __asm("r1") = code == 0 ? 0x20026u : 0x20023u;
  __asm volatile("bkpt 0xab" : : "r"(r0), "r"(r1) : "memory");
  for (;;) {
  }
}
