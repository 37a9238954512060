/* What the fuzz targets share. Each fuzz_NAME.c defines libFuzzer's LLVMFuzzerTestOneInput (and
 * may define LLVMFuzzerInitialize); built with clang -fsanitize=fuzzer it is a fuzzer, built with
 * any compiler and driver.c it replays files (the regression mode the test suite runs). */
#ifndef TENTOU_FUZZ_H
#define TENTOU_FUZZ_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

/* A scratch folder (in /dev/shm when there is one) laid out like models/ (humanoid.yaml and
 * ranges/ linked to the project's, a scenarios/ folder), so that a scenario's relative paths
 * resolve; made once, removed at exit. Run the targets from the project's top folder. */
const char *tnf_workdir(void);
/* Writes the input to WORKDIR/name (e.g. "scenarios/input.yaml") for loaders that read paths;
 * returns the path, or NULL (the input is then skipped) when it cannot be written. */
const char *tnf_input_file(const char *name, const uint8_t *data, size_t size);

#endif
