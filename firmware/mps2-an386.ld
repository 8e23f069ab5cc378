/* Memory map of QEMU's mps2-an386 (ARM AN386: Cortex-M4F on an MPS2 board). Code and constants
 * sit in SSRAM1 at 0 (what flash is on a real controller: not counted as RAM); data, bss, the
 * job and arena buffers and the stack sit in SSRAM2/3 at 0x20000000. The big buffers get their
 * own section so that "static bytes" (data + bss) can be told apart from them. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_BYTES = DEFINED(STACK_BYTES) ? STACK_BYTES : 32K;
ENTRY(reset_handler)

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(.init_array*))
    __init_array_end = .;
    . = ALIGN(8);
  } > CODE

  .ARM.exidx : { *(.ARM.exidx*) } > CODE

  .data :
  {
    _sdata = .;
    *(.data*)
    . = ALIGN(8);
    _edata = .;
  } > RAM AT > CODE
  _sidata = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    _sbss = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(8);
    _ebss = .;
  } > RAM

  .buffers (NOLOAD) :
  {
    . = ALIGN(64);
    *(.job_buffer)
    . = ALIGN(64);
    *(.arena_buffer)
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    _sstack = .;
    . = . + STACK_BYTES;
    _estack = .;
  } > RAM
}
