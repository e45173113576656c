# The paper's idealised twelve-blade rotor (issue 12 items 1, 2; case files in
# data/paper/paper_rotor12_*.toml): Figs 10-11 on a casing ramp at low speed, the
# sweep through mode 1 at EO 6 with and without friction (Figs 12-14), the liner and
# lean (Fig 15). Default variants: the sweeps over the middle 5.2 % of the paper's
# (1.47 s at its 3.5 %/s); long: the paper's whole 5 s sweeps (label long).
# Plots: plot_rotor12.py (python3 + matplotlib), into each run's plots/.
rub_add_suite(validation_paper_rotor12_ramp SOURCES test_rotor12_ramp.cpp TIMEOUT 300)
rub_add_suite(validation_paper_rotor12_sweep SOURCES test_rotor12_sweep.cpp LABELS heavy TIMEOUT 900)
rub_add_suite(validation_paper_rotor12_sweep_long SOURCES test_rotor12_sweep.cpp
              LABELS long TIMEOUT 3600)
target_compile_definitions(validation_paper_rotor12_sweep_long PRIVATE RUB_LONG=1)
rub_add_suite(validation_paper_rotor12_liner SOURCES test_rotor12_liner.cpp LABELS heavy TIMEOUT 900)
rub_add_suite(validation_paper_rotor12_liner_long SOURCES test_rotor12_liner.cpp
              LABELS long TIMEOUT 3600)
target_compile_definitions(validation_paper_rotor12_liner_long PRIVATE RUB_LONG=1)
