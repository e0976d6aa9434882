# libcont/stab.mk -- Floquet stability (Hill, monodromy) and time integration,
# part of libcont/libcont.la.
