/* The mps2-an386 peripherals the firmware uses: CMSDK UART0 (the wire), CMSDK timer 0 (run
 * time in ticks), ARM semihosting (exit status to QEMU). C so that startup.c can use it. */
#pragma once
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BOARD_STACK_PAINT 0x5a17c0deu
#define BOARD_TIMER_HZ 25000000u /* the board's system clock, which clocks the APB timers */

void board_uart_init(void);
void board_uart_put(uint8_t byte);
/* Waits for a byte at most `timeout_ticks` timer ticks; returns -1 when none came. */
int board_uart_get(uint32_t timeout_ticks);
void board_timer_start(void);
uint32_t board_timer_ticks(void);      /* since board_timer_start() */
uint32_t board_stack_high_water(void); /* bytes of stack ever used (painted-stack scan) */
uint32_t board_static_bytes(void);     /* .data + .bss */
/* Ends the program: QEMU exits with 0 for code 0, 1 otherwise. */
__attribute__((noreturn)) void board_exit(int code);
/* Sends a 'T' frame (code, what) and exits with failure; used by the heap trap and faults. */
__attribute__((noreturn)) void board_trap(uint32_t code, const char* what);

#ifdef __cplusplus
}
#endif
