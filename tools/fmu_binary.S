/* The FMU's shared library, built from the project's sources with the program, carried inside
 * `tentou fmu` so that the program always packs the binary of its own build. TNT_FMU_SO is
 * the library's path (set by the Makefile). */
        .section .rodata
        .balign 16
        .globl tnt_fmu_binary
tnt_fmu_binary:
        .incbin TNT_FMU_SO
        .globl tnt_fmu_binary_end
tnt_fmu_binary_end:
        .byte 0
        .section .note.GNU-stack,"",@progbits
