# The paper's idealised twelve-blade rotor (issue 12 items 1, 2; case files in
# data/paper/paper_rotor12_*.toml): Figs 10-11 on a casing ramp at low speed.
# Plots: plot_rotor12.py (python3 + matplotlib), into each run's plots/.
rub_add_suite(validation_paper_rotor12_ramp SOURCES test_rotor12_ramp.cpp TIMEOUT 300)
