# Liner validation, issue 10 item 9(b): a modal blade rubbing a liner at a speed
# where its first mode is k x the rotation frequency wears a k-lobe pattern.
# validation_liner_lobes: k = 3, 4, 6 and the off-resonance control 4.5, 360 cells;
# validation_liner_lobes_long: k = 2, 3, 4, 5, 6, 8 and 4.5, 720 cells, half the step.
rub_add_suite(validation_liner_lobes SOURCES test_liner_lobes.cpp TIMEOUT 600)
rub_add_suite(validation_liner_lobes_long SOURCES test_liner_lobes.cpp LABELS long TIMEOUT 1800)
target_compile_definitions(validation_liner_lobes_long PRIVATE RUB_LONG=1)
