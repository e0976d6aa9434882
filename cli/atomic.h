/* cli/atomic.h -- output safety of the isocont tool (private to cli/):
 * atomic output files and gnuplot images rendered into a temporary.
 *
 * Every file the tool writes goes to a temporary DIR/.NAME.XXXXXX in the
 * directory of the final name (mkstemp, then mode 0666 & ~umask as fopen
 * "w" would give) and is renamed onto NAME only when it was written
 * completely (fflush, fsync, fclose all succeeded): an interrupted or
 * failing run never leaves a truncated file under the final name, and an
 * older file of that name stays until the new one is complete.  "-" is
 * stdout; a name of an open descriptor of the process (/dev/stdout,
 * /dev/stderr, /dev/fd/N, /proc/self/fd/N, also through symbolic links) is
 * written through a copy of that descriptor (in place, at its offset, so
 * "--csv /dev/stdout >> log" appends); an existing non-regular file
 * (/dev/null, a FIFO) is written in place; for a symbolic link the file it
 * points to is replaced.
 *
 * Implemented in cli/atomic.c (POSIX: mkstemp, lstat, posix_spawn); the
 * rest of cli/ uses the cli_* wrappers of out.h, cmd_mount.c (linked
 * alone by tests/t_mount_cli) calls these directly. */
#ifndef ISOCONT_CLI_ATOMIC_H
#define ISOCONT_CLI_ATOMIC_H

#include <stddef.h>
#include <stdio.h>
#include <jansson.h>

/* An output file being written (see cli_open_atomic in out.h). */
typedef struct
{
  FILE *fp;      /* the stream to write: the temporary, or stdout         */
  char *path;    /* final name (owned; NULL for stdout)                   */
  char *tmp;     /* temporary name (owned; NULL for stdout or direct)     */
  int direct;    /* 1: an existing non-regular file (device, FIFO) written
                    in place                                              */
  char err[512]; /* why atomic_commit failed ("" if it did not)          */
} cli_atomic;

/* Opens PATH for writing: a temporary DIR/.NAME.XXXXXX ("-": stdout; an
 * existing device or FIFO: in place).  NULL with a message in err on
 * failure.  Finish with atomic_commit. */
FILE *atomic_open (const char *path, cli_atomic *a, char *err, size_t errlen);
/* Closes a->fp; when ok and every write succeeded, renames the temporary
 * onto the final name, else deletes it (message in a->err).  Returns 0 or
 * -1. */
int atomic_commit (cli_atomic *a, int ok);
/* json_dumpf of root to path through atomic_open/atomic_commit.  Returns
 * 0 or -1 (message in err). */
int atomic_json_write (json_t *root, const char *path, size_t flags,
                       char *err, size_t errlen);
/* Writes the gnuplot output lines of a script for image: the temporary
 * isocont_output when isocont renders it (atomic_gp_render), else image. */
void atomic_gp_output (FILE *fp, const char *image);
/* 1 if a gnuplot executable was found by configure. */
int atomic_gp_available (void);
/* Runs gnuplot on script, rendering into a temporary renamed onto image;
 * *rendered = 1 on success.  Returns 0 or -1 (message in err). */
int atomic_gp_render (const char *script, const char *image, int *rendered,
                      char *err, size_t errlen);

#endif /* ISOCONT_CLI_ATOMIC_H */
