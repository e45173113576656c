// rubhb: placeholder front end until the case loader lands.
#include <cstring>
#include <iostream>

#include "rub/cases/version.hpp"

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--version") == 0) {
    std::cout << "rubhb " << rub::version_string() << "\n";
    return 0;
  }
  std::cerr << "rubhb: not available yet\n";
  return 1;
}
