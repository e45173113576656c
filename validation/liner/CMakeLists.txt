# Liner validation suites (issue 10 item 9): (c) rubtm's worn profile frozen into
# rubhb against the transient continued on the frozen liner.
rub_add_suite(validation_liner_frozen SOURCES test_liner_frozen_hb_tm.cpp TIMEOUT 600)
