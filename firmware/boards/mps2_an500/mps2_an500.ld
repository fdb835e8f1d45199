/* Linker script of the qemu MPS2 AN500 board (Cortex-M7).
 * FLASH: ZBT SSRAM1 at 0x0 (qemu loads the image there; the vector table sits
 * at its start, where VTOR points on reset). RAM: ZBT SSRAM2/3 at 0x20000000.
 * The stack grows down from the top of RAM; what lies between the end of .bss
 * and the stack's reserve is the heap of test binaries only (the firmware
 * image links a failing _sbrk, so it has none). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)
/* The vector table is reached by nothing but the hardware: keep it. */
EXTERN(sextant_vector_table)

/* The stack's reserve: 256 KiB for test binaries; images may set less with
 * -Wl,--defsym=__stack_size=... (the firmware image does). */
__stack_size = DEFINED(__stack_size) ? __stack_size : 256K;

SECTIONS
{
  .isr_vector : {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : {
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init))
    KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH

  /* Unwind tables (test binaries use exceptions; the firmware image has none). */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .preinit_array : {
    PROVIDE_HIDDEN(__preinit_array_start = .);
    KEEP(*(.preinit_array*))
    PROVIDE_HIDDEN(__preinit_array_end = .);
  } > FLASH
  .init_array : {
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    PROVIDE_HIDDEN(__init_array_end = .);
  } > FLASH
  .fini_array : {
    PROVIDE_HIDDEN(__fini_array_start = .);
    KEEP(*(SORT(.fini_array.*)))
    KEEP(*(.fini_array*))
    PROVIDE_HIDDEN(__fini_array_end = .);
  } > FLASH

  /* Initialised data: stored in FLASH after the code, copied to RAM on reset. */
  __data_load = LOADADDR(.data);
  .data : {
    . = ALIGN(8);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > FLASH

  .bss (NOLOAD) : {
    . = ALIGN(8);
    __bss_start = .;
    __bss_start__ = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
    __bss_end__ = .;
  } > RAM

  /* Heap of test binaries: from here up to the stack's reserve. */
  . = ALIGN(8);
  __heap_start = .;
  end = .;
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  __heap_limit = __stack_top - __stack_size;
  ASSERT(__heap_start <= __heap_limit, "RAM overflow: .data + .bss + stack exceed 4 MiB")
  /* An image may state the RAM a real part offers (-Wl,--defsym=__ram_budget=...):
   * .data + .bss + the stack's reserve must fit in it. */
  __ram_budget = DEFINED(__ram_budget) ? __ram_budget : LENGTH(RAM);
  ASSERT((__heap_start - ORIGIN(RAM)) + __stack_size <= __ram_budget,
         "RAM budget exceeded: .data + .bss + stack reserve > __ram_budget")

  /DISCARD/ : { *(.note.GNU-stack) }
}
