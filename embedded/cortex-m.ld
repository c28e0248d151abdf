/* Memory of the MPS2 boards QEMU models for the Cortex-M4 (mps2-an386) and the Cortex-M7
 * (mps2-an500): 4 MiB of SSRAM at 0 that QEMU loads the image into and that stands for the
 * flash here, and 4 MiB of SSRAM at 0x20000000 for data, bss and the stack. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* The stack: its top is the first entry of the vector table; the harness paints
 * the STACK_SIZE bytes below it to measure what a step uses. */
STACK_SIZE = 0x4000;

ENTRY(nhm_reset_handler)

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    .data :
    {
        . = ALIGN(4);
        nhm_data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        nhm_data_end = .;
    } > RAM AT > FLASH
    nhm_data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        nhm_bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        nhm_bss_end = .;
    } > RAM

    .stack (NOLOAD) :
    {
        . = ALIGN(8);
        nhm_stack_bottom = .;
        . = . + STACK_SIZE;
        . = ALIGN(8);
        nhm_stack_top = .;
    } > RAM

    /* newlib's sbrk: the heap is never used by the controllers, but libc may link it */
    end = .;
    PROVIDE(_end = .);
}
