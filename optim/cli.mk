# optim/cli.mk -- "isocont optimise" (issue 4); included after cli/local.mk,
# which must define cli_isocont_SOURCES / _LDADD with '=' first.
cli_isocont_SOURCES += cli/cmd_optimise.c
cli_isocont_LDADD += optim/libopt.la
cli_isocont_CFLAGS += $(NLOPT_CFLAGS)
