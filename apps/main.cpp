#include <iostream>

#include "fieldguide/app/cli.hpp"

int main(int argc, char** argv) {
  return fieldguide::app::run_cli(argc, argv, std::cout, std::cerr);
}
