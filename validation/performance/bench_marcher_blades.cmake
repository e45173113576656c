# rubtm cost per step against the blades and points in contact (bench_marcher_blades.cpp,
# issue 9's performance point): tip_contact, 12 / 120 blades x 3 points, 24- / 240-node
# rings, three operating points. Prints figures and ratios; asserts no timing.
add_executable(bench_marcher_blades ${CMAKE_CURRENT_LIST_DIR}/bench_marcher_blades.cpp)
target_compile_options(bench_marcher_blades PRIVATE -Wall -Wextra)
target_link_libraries(bench_marcher_blades PRIVATE rub::timedomain rub::elements rub::model)
target_compile_definitions(bench_marcher_blades PRIVATE
  RUB_PAPER_ROTOR_DIR="${PROJECT_SOURCE_DIR}/data/models/paper_rotor")
add_test(NAME bench_marcher_blades COMMAND bench_marcher_blades)
set_tests_properties(bench_marcher_blades PROPERTIES LABELS performance TIMEOUT 1800)
