/* Linker script for the auvlos firmware images on the Arm MPS2 boards modelled by QEMU
 * (mps2-an386: Cortex-M4, mps2-an500: Cortex-M7). Both map code at 0x00000000 and SRAM at
 * 0x20000000 (4 MiB each). Real boards: adjust MEMORY and the stack size, keep the rest. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = 16K;

SECTIONS
{
  .text :
  {
    /* --gc-sections would drop the vector table: nothing references it. */
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init))
    KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    PROVIDE_HIDDEN(__preinit_array_start = .);
    KEEP(*(.preinit_array))
    PROVIDE_HIDDEN(__preinit_array_end = .);
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    PROVIDE_HIDDEN(__init_array_end = .);
    PROVIDE_HIDDEN(__fini_array_start = .);
    KEEP(*(SORT(.fini_array.*)))
    KEEP(*(.fini_array))
    PROVIDE_HIDDEN(__fini_array_end = .);
  } > FLASH

  /* Initialised data: stored in FLASH, copied to RAM by the start-up code. */
  .data :
  {
    . = ALIGN(4);
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > FLASH
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start__ = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  /* Kept across a reset: the start-up code neither loads nor clears it (a boot counter). */
  .noinit (NOLOAD) :
  {
    . = ALIGN(4);
    *(.noinit .noinit.*)
    . = ALIGN(4);
  } > RAM

  /* Heap for the semihosting test image only (newlib's stdio); the firmware image has no
   * allocator and its symbol check proves it. */
  . = ALIGN(8);
  end = .;
  PROVIDE(_end = .);

  /* The stack fills the top of RAM, growing down towards the heap. */
  __stack_top__ = ORIGIN(RAM) + LENGTH(RAM);
  __stack_bottom__ = __stack_top__ - STACK_SIZE;
  ASSERT(end <= __stack_bottom__, "auvlos: RAM overflow, no room for the stack")
}
