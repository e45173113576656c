add_executable(rubcms main.cpp cms_job.cpp ccx_run.cpp json_text.cpp)
target_link_libraries(rubcms PRIVATE rub::cases rub::model Boost::program_options)
target_compile_options(rubcms PRIVATE -Wall -Wextra)
# --plot runs scripts/models/plot_cms.py from the source tree (RUB_SCRIPTS overrides).
target_compile_definitions(rubcms PRIVATE RUB_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
install(TARGETS rubcms RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The committed reduced models in data/models/, regenerated from scratch with gmsh and
# calculix-ccx (never built by default): cmake --build build --target model_blades
foreach(model blades bladed_disk rotor37)
  string(REPLACE "blades" "blade" script ${model})
  add_custom_target(model_${model}
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/models/make_${script}.py --rubcms $<TARGET_FILE:rubcms>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DEPENDS rubcms USES_TERMINAL
    COMMENT "Regenerating data/models (${model}) with gmsh, ccx and rubcms")
endforeach()
