/* Linker script: the fixed-point core's Cortex-M3 images for the Arm MPS2 AN385 FPGA image
 * (QEMU mps2-an385): code from ZBT SSRAM1 at 0 (the vector table at 0), data in ZBT SSRAM2
 * at 0x20000000. Regions sized like the vehicle MCU of the budgets (docs/fixed-point.md);
 * the budgets are checked after the link by cmake/check_firmware_image.py.
 * A fixed stack at the bottom of RAM (an overflow faults below RAM instead of overwriting
 * data), then .data and .bss; no heap section and no _sbrk. */
ENTRY(auv_reset_handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 1024K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

auv_stack_size = 8K;

SECTIONS
{
  .isr_vector : ALIGN(4)
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  .init_array : ALIGN(4)
  {
    auv_init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    auv_init_array_end = .;
  } > FLASH

  /* Kept, not discarded, so that the image check sees any unwinding table that got in. */
  .ARM.exidx : ALIGN(4)
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH
  .ARM.extab : ALIGN(4)
  {
    *(.ARM.extab* .gnu.linkonce.armextab.*)
  } > FLASH
  .eh_frame : ALIGN(4)
  {
    KEEP(*(.eh_frame))
  } > FLASH

  .stack (NOLOAD) : ALIGN(8)
  {
    auv_stack_bottom = .;
    . = . + auv_stack_size;
    auv_stack_top = .;
  } > RAM

  .data : ALIGN(4)
  {
    auv_data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    auv_data_end = .;
  } > RAM AT > FLASH
  auv_data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    auv_bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    auv_bss_end = .;
  } > RAM

  /DISCARD/ :
  {
    *(.fini_array*)
    *(.comment)
  }
}
