set(_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
foreach(t test_dof_map test_modal test_text_input test_matrix_market test_dof_csv test_dmig
          test_op4 test_model_files test_reader_robustness
          test_linear_model test_sparse_cholesky test_sparse_eigen test_craig_bampton test_calculix
          test_model_writers)
  rub_add_test(${t} SOURCES ${t}.cpp LIBS rub::model)
  target_compile_definitions(${t} PRIVATE RUB_MODEL_TEST_DATA="${_data}")
endforeach()
