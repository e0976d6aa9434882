# isolators/mount.mk -- fragment of the top-level Makefile.am (owner: see first lines)
