# rubhb against NLvib (bench_nlvib.cpp, issue 13 item 5): NLvib's Duffing FRF by
# rubhb and, with Octave and NLVIB_DIR naming an NLvib folder, by NLvib
# (bench_nlvib_duffing.m); both timings, the ratio and the peak difference side by
# side. Printed only.
add_executable(bench_nlvib ${CMAKE_CURRENT_LIST_DIR}/bench_nlvib.cpp)
target_compile_options(bench_nlvib PRIVATE -Wall -Wextra)
target_link_libraries(bench_nlvib PRIVATE rub::cases rub::harmonic)
add_test(NAME bench_nlvib
         COMMAND bench_nlvib ${PROJECT_SOURCE_DIR}/data/examples/nlvib_duffing.toml
                 ${CMAKE_CURRENT_LIST_DIR}/bench_nlvib_duffing.m)
set_tests_properties(bench_nlvib PROPERTIES LABELS performance TIMEOUT 900)
