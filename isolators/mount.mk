# isolators/mount.mk -- fragment of the top-level Makefile.am (owner: mount, issue 5)
# Six-DOF linear mount analysis (SPEC 5.7): library sources, CLI, tests, examples.
pkginclude_HEADERS += isolators/mount6.h
cli_isocont_SOURCES += cli/cmd_mount.c
