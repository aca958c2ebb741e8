/* A libFuzzer stand-in for builds without clang: runs the fuzz target on
 * every file of the corpus folders given, then on N random inputs of up to
 * 4 KiB from a fixed seed, so a default test run replays the same inputs.
 *
 *   fuzz-NAME [--random N] [--seed S] CORPUS_DIR_OR_FILE...
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"

static int
run_file (const char *path)
{
  FILE *f = fopen (path, "rb");
  if (f == NULL)
    return 0;
  static uint8_t buf[1 << 20];
  size_t n = fread (buf, 1, sizeof buf, f);
  fclose (f);
  LLVMFuzzerTestOneInput (buf, n);
  return 1;
}

static int
run_path (const char *path)
{
  DIR *d = opendir (path);
  if (d == NULL)
    return run_file (path);
  int count = 0;
  struct dirent *e;
  while ((e = readdir (d)) != NULL) {
    if (e->d_name[0] == '.')
      continue;
    char full[4096];
    snprintf (full, sizeof full, "%s/%s", path, e->d_name);
    count += run_file (full);
  }
  closedir (d);
  return count;
}

/* splitmix64: the inputs need not be good random numbers, only the same. */
static uint64_t
next (uint64_t *s)
{
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

int
main (int argc, char **argv)
{
  long random_inputs = 0;
  uint64_t seed = 1;
  int files = 0;
  for (int i = 1; i < argc; i++) {
    if (strcmp (argv[i], "--random") == 0 && i + 1 < argc)
      random_inputs = strtol (argv[++i], NULL, 10);
    else if (strcmp (argv[i], "--seed") == 0 && i + 1 < argc)
      seed = strtoull (argv[++i], NULL, 10);
    else
      files += run_path (argv[i]);
  }
  static uint8_t buf[4096];
  for (long k = 0; k < random_inputs; k++) {
    size_t n = next (&seed) % sizeof buf;
    for (size_t j = 0; j < n; j++)
      buf[j] = (uint8_t) next (&seed);
    /* Half the inputs printable, which the text parsers get further with. */
    if (k % 2)
      for (size_t j = 0; j < n; j++)
        buf[j] = (uint8_t) (" ,;.-+0123456789e\n"[buf[j] % 18]);
    LLVMFuzzerTestOneInput (buf, n);
  }
  printf ("replayed %d corpus files and %ld random inputs\n", files,
      random_inputs);
  return 0;
}
