// update_element_docs FILE: rewrites the element reference block of FILE
// (data/examples/README.md) from the declarations. Run through
//   cmake --build build --target element_docs
#include <fstream>
#include <iostream>
#include <sstream>

#include "rub/elements/element_reference.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: update_element_docs README.md\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "update_element_docs: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::ostringstream s;
  s << in.rdbuf();
  in.close();
  try {
    const std::string old = s.str();
    const std::string updated = rub::replace_reference_block(old, rub::element_reference_markdown());
    if (updated == old) {
      std::cout << argv[1] << ": the element reference is up to date\n";
      return 0;
    }
    std::ofstream out(argv[1]);
    out << updated;
    if (!out) {
      std::cerr << "update_element_docs: cannot write " << argv[1] << "\n";
      return 1;
    }
    std::cout << argv[1] << ": element reference rewritten\n";
  } catch (const std::exception& e) {
    std::cerr << "update_element_docs: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  }
  return 0;
}
