# The bladed_stage example model (data/examples/bladed_stage): its generator, a
# check that the committed files are what it writes (label unit), and the
# cross-domain suite: rubhb vs rubtm on six reduced blades against an oval casing.
add_executable(generate_bladed_stage
  ${PROJECT_SOURCE_DIR}/data/examples/bladed_stage/generate_bladed_stage.cpp)
target_compile_options(generate_bladed_stage PRIVATE -Wall -Wextra)
target_link_libraries(generate_bladed_stage PRIVATE Eigen3::Eigen)
add_test(NAME test_bladed_stage_model
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:generate_bladed_stage>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/model
          -DCOMMITTED=${PROJECT_SOURCE_DIR}/data/examples/bladed_stage
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_model.cmake)
set_tests_properties(test_bladed_stage_model PROPERTIES LABELS unit)
rub_add_suite(validation_tip_contact SOURCES test_tip_contact_hb_tm.cpp TIMEOUT 600)
rub_add_suite(validation_tip_contact_long SOURCES test_tip_contact_hb_tm.cpp LABELS long TIMEOUT 1800)
target_compile_definitions(validation_tip_contact_long PRIVATE RUB_LONG=1)
