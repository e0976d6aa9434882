/* cli/cli.h -- subcommands of the isocont command-line tool.
 *
 * Each subcommand takes the arguments after its name (argv[0] is the
 * subcommand name) and returns the process exit status:
 *   0 success, 1 usage or input error (message on stderr),
 *   2 numerical failure (what was computed is still written),
 *   3 I/O error (no truncated file is left: outputs are written to a
 *     temporary name and renamed on success),
 *   130 / 143 interrupted by SIGINT / SIGTERM (128 + signal number): the
 *     run stopped cleanly and what it finished is written.
 * (The full table lives in doc/errors.md.) */
#ifndef ISOCONT_CLI_H
#define ISOCONT_CLI_H

#ifdef __cplusplus
extern "C" {
#endif

enum
{
  CLI_OK = 0,
  CLI_EUSAGE = 1,
  CLI_ENUMERIC = 2,
  CLI_EIO = 3,
  CLI_EINTR = 130, /* stopped by SIGINT (128 + 2); finished part written  */
  CLI_ETERM = 143  /* stopped by SIGTERM (128 + 15); finished part written */
};

int cli_frf (int argc, char **argv);      /* isocont frf MODEL ...        */
int cli_models (int argc, char **argv);   /* isocont models               */
int cli_mount (int argc, char **argv);    /* isocont mount ANALYSIS ...   */
int cli_validate (int argc, char **argv); /* isocont validate MODEL ...   */
int cli_identify (int argc, char **argv); /* isocont identify rubber ...  */
int cli_optimise (int argc, char **argv); /* isocont optimise MODEL ...   */
int cli_taylor_map (int argc, char **argv); /* isocont taylor-map ... */
int cli_folds (int argc, char **argv);    /* isocont folds MODEL ...      */
int cli_cont (int argc, char **argv);     /* isocont cont MODEL ...       */
int cli_backbone (int argc, char **argv); /* isocont backbone MODEL ...   */
int cli_orbit (int argc, char **argv);    /* isocont orbit MODEL ...      */
int cli_sweep (int argc, char **argv);    /* isocont sweep MODEL ...      */
int cli_plot (int argc, char **argv);     /* isocont plot A.csv B.csv ... */
int cli_report (int argc, char **argv);   /* isocont report --out DIR ... */
int cli_serve (int argc, char **argv);    /* isocont serve [--port N] ... */
int cli_attractors (int argc, char **argv); /* isocont attractors MODEL ... */

#ifdef __cplusplus
}
#endif

#endif /* ISOCONT_CLI_H */
