# rubcms, the Craig-Bampton front end. test_rubcms_cli (label unit) needs no CalculiX;
# test_rubcms_ccx (label models) runs ccx and gmsh (Debian's calculix-ccx and gmsh).
rub_add_test(test_rubcms_cli SOURCES test_rubcms_cli.cpp LIBS rub::model)
target_compile_definitions(test_rubcms_cli PRIVATE RUB_RUBCMS="$<TARGET_FILE:rubcms>"
                                                   RUB_MODEL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/model/data")
add_dependencies(test_rubcms_cli rubcms)

rub_add_test(test_rubcms_ccx SOURCES test_rubcms_ccx.cpp LIBS rub::model LABELS models TIMEOUT 600)
target_compile_definitions(test_rubcms_ccx PRIVATE RUB_RUBCMS="$<TARGET_FILE:rubcms>"
                                                   RUB_MODEL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/model/data")
add_dependencies(test_rubcms_ccx rubcms)

# The committed models of data/models/ (label unit: reads them, no gmsh or ccx).
rub_add_test(test_committed_models SOURCES test_committed_models.cpp LIBS rub::model)
target_compile_definitions(test_committed_models PRIVATE RUB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Regenerating committed models from scratch (gmsh + ccx + rubcms) reproduces their
# frequencies to 1e-6 (label models). The disk's run also holds the regenerated model to
# its physics: sector faces matched, ccx's cyclic-symmetry reference, degenerate pairs.
set(_regen ${CMAKE_CURRENT_BINARY_DIR}/regenerated)
add_test(NAME test_model_blade_regenerate
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/models/make_blade.py --design A --one-speed
                 --rubcms $<TARGET_FILE:rubcms> --out ${_regen}/blade_a --work ${_regen}/blade_a_work
                 --check ${PROJECT_SOURCE_DIR}/data/models/blade_a)
add_test(NAME test_model_bladed_disk_regenerate
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/models/make_bladed_disk.py --only 102
                 --rubcms $<TARGET_FILE:rubcms> --out ${_regen}/bladed_disk_102 --work ${_regen}/bladed_disk_work
                 --check ${PROJECT_SOURCE_DIR}/data/models/bladed_disk_102)
set_tests_properties(test_model_blade_regenerate test_model_bladed_disk_regenerate
                     PROPERTIES LABELS "models;long" TIMEOUT 900)
