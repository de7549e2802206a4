/* Linker script: the bare-metal images for the Arm MPS2 FPGA images, the Cortex-M4F's AN386
 * and the Cortex-M3's AN385 (and QEMU's mps2-an386 / mps2-an385: the same memory map). Code runs from ZBT SSRAM1 at 0 (the vector table must sit at 0: VTOR resets
 * there), data in ZBT SSRAM2 at 0x20000000. The regions are sized like the vehicle MCU we
 * budget for (docs/embedded.md): 1 MiB flash, 128 KiB RAM; the tighter budgets are checked
 * after the link by cmake/check_firmware_image.py.
 *
 * The last 4 KiB of flash hold the bus key alone (.auv_bus_key, docs/security.md): a page of
 * its own, erased (0xFF) in the image as built, written by scripts/provision-key. The 8 KiB
 * before it are the freshness store's two pages (.auv_freshness, hal/flash/
 * flash_freshness_store.hpp), and the 8 KiB before those the two pages of a rotated bus key
 * (.auv_rotated_key, hal/flash/flash_key_store.hpp), neither of them in the image (NOLOAD:
 * an update keeps what the node stored).
 *
 * RAM layout: a fixed stack at the bottom, then .data and .bss. The stack grows down
 * towards the start of RAM, so an overflow faults (below RAM) instead of silently
 * overwriting static data. There is no heap section and no _sbrk: anything that pulls
 * malloc in fails to link or fails the image check. */
ENTRY(auv_reset_handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 1004K
  ROTATED (rw): ORIGIN = 0x000FB000, LENGTH = 8K
  FRESH (rw)  : ORIGIN = 0x000FD000, LENGTH = 8K
  KEY   (r)   : ORIGIN = 0x000FF000, LENGTH = 4K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

/* Main stack, checked against the -fstack-usage worst case (docs/embedded.md). */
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

  /* Constructors of objects with static storage (run by the reset handler). */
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

  /* The freshness store's two pages and the rotated key's two pages: NOLOAD, so that an
   * image written to the flash (a firmware update) leaves what the node stored there: a
   * node that forgot its freshness would take recorded groups again, and one that forgot
   * its rotated key would fall back to the provisioned one. A new board's flash reads
   * erased (0xFF): empty stores. QEMU's MPS2 "flash" is RAM and reads zero: the freshness
   * store refuses that (the streams stop) and the key store finds no key (the provisioned
   * one is used), so a run of the node image under QEMU must erase these pages before the
   * node starts (the node image does not run under QEMU yet: issue 12). */
  .auv_freshness (NOLOAD) : ALIGN(4096)
  {
    auv_freshness_start = .;
    . = auv_freshness_start + 8K;
    auv_freshness_end = .;
  } > FRESH

  .auv_rotated_key (NOLOAD) : ALIGN(4096)
  {
    auv_rotated_key_start = .;
    . = auv_rotated_key_start + 8K;
  } > ROTATED

  /* The bus key's page: only the key, nothing the image's code or checks put there. */
  .auv_bus_key : ALIGN(4)
  {
    KEEP(*(.auv_bus_key))
  } > KEY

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

  /* Destructors never run: the firmware never returns from main. */
  /DISCARD/ :
  {
    *(.fini_array*)
    *(.comment)
  }
}
