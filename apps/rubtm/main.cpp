// rubtm: thin front end; the command line lives in libs/cases (rub/cases/cli.hpp).
#include "rub/cases/cli.hpp"

int main(int argc, char** argv) { return rub::run_cli(rub::App::rubtm, argc, argv); }
