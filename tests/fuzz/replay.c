/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * replay.c - a plain main for fuzz_core.c without libFuzzer: runs LLVMFuzzerTestOneInput
 * once on every file named on the command line (directories: every regular file in them),
 * so that the corpus (and any crash reproducer) replays under ASan/UBSan with cc.
 * Prints "replay: N inputs" and exits 0; a violated property aborts, as under libFuzzer.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static long n_inputs = 0;

static int run_file(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        fprintf(stderr, "replay: cannot open %s\n", path);
        return 1;
    }
    uint8_t buf[1 << 16];
    const size_t n = fread(buf, 1, sizeof buf, fp);
    fclose(fp);
    LLVMFuzzerTestOneInput(buf, n);
    ++n_inputs;
    return 0;
}

int main(int argc, char **argv)
{
    int bad = 0;
    for (int i = 1; i < argc; ++i) {
        struct stat st;
        if (stat(argv[i], &st) != 0) {
            fprintf(stderr, "replay: no such file %s\n", argv[i]);
            bad = 1;
        } else if (S_ISDIR(st.st_mode)) {
            DIR *d = opendir(argv[i]);
            struct dirent *e;
            while (d && (e = readdir(d)) != NULL) {
                char path[4096];
                snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
                if (stat(path, &st) == 0 && S_ISREG(st.st_mode)) {
                    bad |= run_file(path);
                }
            }
            if (d) {
                closedir(d);
            }
        } else {
            bad |= run_file(argv[i]);
        }
    }
    printf("replay: %ld inputs, all properties held\n", n_inputs);
    return bad;
}
