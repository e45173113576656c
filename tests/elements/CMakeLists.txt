# Element library tests: one file per unit, test_<unit>.cpp, each one doctest
# executable (label unit). New files are picked up without a line here.
file(GLOB _rub_element_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(RUB_SANITIZE)  # the allocation counter interposes malloc, which ASan owns
  list(FILTER _rub_element_tests EXCLUDE REGEX "/test_(liner_)?no_allocation\\.cpp$")
endif()
foreach(file ${_rub_element_tests})
  get_filename_component(t ${file} NAME_WE)
  rub_add_test(${t} SOURCES ${file} LIBS rub::elements)
endforeach()
target_compile_definitions(test_element_docs PRIVATE RUB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The generator of the element reference in data/examples/README.md:
#   cmake --build build --target element_docs
add_executable(update_element_docs update_element_docs.cpp)
target_compile_options(update_element_docs PRIVATE -Wall -Wextra)
target_link_libraries(update_element_docs PRIVATE rub::elements)
add_custom_target(element_docs
  COMMAND update_element_docs ${PROJECT_SOURCE_DIR}/data/examples/README.md
  COMMENT "Rewriting the element reference of data/examples/README.md from the declarations")
