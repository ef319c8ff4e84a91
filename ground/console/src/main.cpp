// mvip-ground: the operator console (docs/operations.md, "Ground console").
#include <iostream>

#include "mvip/ground/console_app.hpp"

int main(int argc, char** argv) { return mvip::ground::run_console(argc, argv, std::cout, std::cerr); }
