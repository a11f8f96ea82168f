/* QEMU mps2-an386 (Cortex-M4F): code in the 4 MB SSRAM1 at 0x0 standing in for flash, data
 * in SSRAM2 at 0x20000000. Sized like a small motor-controller MCU, not like the board.
 * There is no heap: no `end` symbol and no heap region, so an sbrk that survived garbage
 * collection would fail to link. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 64K
}

ENTRY(Reset_Handler)

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text .text.*)
    KEEP(*(.init)) KEEP(*(.fini))
  } > FLASH

  .rodata : { *(.rodata .rodata.*) } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array :
  {
    __init_array_start__ = .;
    KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array))
    __init_array_end__ = .;
  } > FLASH

  .data :
  {
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > FLASH
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    __bss_start__ = .;
    *(.bss .bss.*) *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  __stack_top__ = ORIGIN(RAM) + LENGTH(RAM);
}

/* The generator must not bring an allocator in (see tools/firmware-check). */
ASSERT(!DEFINED(malloc) && !DEFINED(_malloc_r) && !DEFINED(free) && !DEFINED(_free_r),
       "a heap allocator was linked")
