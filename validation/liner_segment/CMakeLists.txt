# Liner validation, issue 10 item 9(a): an advancing casing segment cut through an
# abradable liner reaches the steady state of PHYSICS.md section 6 (per-pass cut
# v T_pass, peak load D^-1(v T_pass), wear rate v). validation_liner_segment: 720
# cells, 10 revolutions; validation_liner_segment_long: 1440 cells, 20 revolutions,
# the tighter tolerance.
rub_add_suite(validation_liner_segment SOURCES test_liner_segment.cpp TIMEOUT 600)
rub_add_suite(validation_liner_segment_long SOURCES test_liner_segment.cpp LABELS long TIMEOUT 1800)
target_compile_definitions(validation_liner_segment_long PRIVATE RUB_LONG=1)
