# Time-marcher benchmark: the paper-sized rotor/casing rub (bench_marcher.cpp),
# condensed Newton against a full Newton. Prints figures; asserts no timing.
add_executable(bench_marcher ${CMAKE_CURRENT_LIST_DIR}/bench_marcher.cpp)
target_compile_options(bench_marcher PRIVATE -Wall -Wextra)
target_link_libraries(bench_marcher PRIVATE rub::timedomain rub::model)
target_compile_definitions(bench_marcher PRIVATE
  RUB_PAPER_ROTOR_DIR="${PROJECT_SOURCE_DIR}/data/models/paper_rotor")
add_test(NAME bench_marcher COMMAND bench_marcher)
set_tests_properties(bench_marcher PROPERTIES LABELS performance TIMEOUT 1800)

# The generator of the benchmark model (its output is committed).
add_executable(generate_paper_rotor ${PROJECT_SOURCE_DIR}/data/models/paper_rotor/generate_paper_rotor.cpp)
target_compile_options(generate_paper_rotor PRIVATE -Wall -Wextra)
target_link_libraries(generate_paper_rotor PRIVATE Eigen3::Eigen)
