# The peer harness (issue 13 item 2), optional: bench_peer_cvode is built only when
# SUNDIALS (Debian's libsundials-dev: CVODE, dense and KLU solvers) is found; it is
# not in scripts/install-deps.sh. peers/peer_scipy.py (scipy Radau and BDF) and
# peers/plot_work_precision.py draw on its CSV output.
find_package(SUNDIALS CONFIG QUIET)
if(SUNDIALS_FOUND AND TARGET SUNDIALS::cvode_shared AND TARGET SUNDIALS::sunlinsolklu_shared)
  add_executable(bench_peer_cvode ${CMAKE_CURRENT_LIST_DIR}/peers/bench_peer_cvode.cpp)
  target_compile_options(bench_peer_cvode PRIVATE -Wall -Wextra)
  target_link_libraries(bench_peer_cvode PRIVATE rub::cases rub::structure rub::timedomain
    SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixsparse_shared
    SUNDIALS::sunlinsolklu_shared)
  target_compile_definitions(bench_peer_cvode PRIVATE
    RUB_PEER_CASE="${CMAKE_CURRENT_LIST_DIR}/peers/paper_rotor_snub.toml")
  add_test(NAME bench_peer_cvode COMMAND bench_peer_cvode ${CMAKE_CURRENT_BINARY_DIR}/peers)
  set_tests_properties(bench_peer_cvode PROPERTIES LABELS performance TIMEOUT 3600)
  message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: bench_peer_cvode is built")
else()
  message(STATUS "SUNDIALS not found: bench_peer_cvode is not built")
endif()
