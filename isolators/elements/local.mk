# isolators/elements/local.mk -- the nonlinear force laws shared by the models and system files (private)
ISO_PARTS += isolators/elements/libiso_elements.la
isolators_elements_libiso_elements_la_SOURCES = \
	isolators/elements/elements.h \
	isolators/elements/smooth.c \
	isolators/elements/contact.c \
	isolators/elements/friction_aft.c \
	isolators/elements/friction_df.c \
	isolators/elements/hybrid.c \
	isolators/elements/friction_td.c
ISO_ALL_SRC += $(isolators_elements_libiso_elements_la_SOURCES)
isolators_elements_libiso_elements_la_CPPFLAGS = $(ISO_INC_ELEMENTS)
isolators_elements_libiso_elements_la_CFLAGS = $(ISO_LIB_CFLAGS)
