# bench/local.mk -- fragment of the top-level Makefile.am
