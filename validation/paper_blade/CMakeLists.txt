# The paper's full-chord blade example (issue 12 item 3): data/paper/paper_blade_{a,b}.toml.
# validation_paper_blade: isolated snubs, the density series, the wear map, hold and
# decelerate on blade A; validation_paper_blade_threshold: the critical density of both
# designs by rubstudy --find-threshold (data/paper/paper_blade_threshold.toml).
rub_add_suite(validation_paper_blade SOURCES test_paper_blade.cpp blade_runs.cpp LABELS heavy TIMEOUT 900)
rub_add_suite(validation_paper_blade_threshold SOURCES test_paper_blade_threshold.cpp blade_runs.cpp LABELS heavy TIMEOUT 900)
