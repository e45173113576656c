# Benchmarks: each <name>.cmake fragment here adds its executables. Benchmarks print
# figures and ratios against a reference run; they never assert wall-clock limits.
# Targets are built with the project but not run by CTest's default label set:
# they carry the label `performance`.
file(GLOB _rub_bench_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(fragment ${_rub_bench_fragments})
  include(${fragment})
endforeach()
