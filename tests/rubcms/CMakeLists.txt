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
