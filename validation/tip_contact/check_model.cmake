# Runs the bladed_stage generator into OUT and compares its files with the
# committed ones in COMMITTED: the example's model is what the committed code writes.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${GENERATOR} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generate_bladed_stage failed: ${rc}")
endif()
foreach(f M.mtx K.mtx dofs.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${f} ${COMMITTED}/${f}
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${COMMITTED}/${f} differs from what generate_bladed_stage writes: "
                        "regenerate it (generate_bladed_stage ${COMMITTED})")
  endif()
endforeach()
