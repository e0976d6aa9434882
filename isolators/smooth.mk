# isolators/smooth.mk -- fragment of the top-level Makefile.am (owner: smooth, issue 3)
# Smooth isolator models: QZS/HSLDS (exact, Taylor, load deviation, geometric
# damping) and the rubber isolator with its identification from measurements.
isolators_libiso_la_SOURCES += isolators/qzs.c isolators/rubber.c
