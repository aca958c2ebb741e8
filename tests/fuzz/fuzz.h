/* The libFuzzer entry point every fuzz target defines. Built with clang's
 * -fsanitize=fuzzer (meson -Dlibfuzzer=true) it is driven by libFuzzer;
 * otherwise by replay.c, which needs no clang. */
#ifndef CT_FUZZ_H
#define CT_FUZZ_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput (const uint8_t *data, size_t size);

#endif
