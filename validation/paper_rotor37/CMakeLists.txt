# The NASA rotor 37 rubbing benchmark (issue 12 item 4): data/paper/paper_rotor37.toml,
# rubtm 50 revolutions from rest and rubhb at and around 1344 rad/s.
rub_add_suite(validation_paper_rotor37 SOURCES test_paper_rotor37.cpp LABELS heavy TIMEOUT 900)
