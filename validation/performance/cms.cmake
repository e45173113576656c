# Craig-Bampton reduction benchmark (bench_cms.py drives bench_cms over meshes made by
# gmsh and matrices written by ccx; needs Debian's gmsh and calculix-ccx).
add_executable(bench_cms ${CMAKE_CURRENT_LIST_DIR}/bench_cms.cpp)
target_link_libraries(bench_cms PRIVATE rub::model)
target_compile_options(bench_cms PRIVATE -Wall -Wextra)
add_test(NAME bench_cms COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/bench_cms.py
                                --bench $<TARGET_FILE:bench_cms> --work ${CMAKE_BINARY_DIR}/bench_cms_work)
set_tests_properties(bench_cms PROPERTIES LABELS performance TIMEOUT 3600)
