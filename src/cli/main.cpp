#include <iostream>

#include "output_file.hpp"
#include "run.hpp"

int main(int argc, char** argv) {
  // Past `ulimit -f` a write then fails with EFBIG and is reported (exit 1) like a full disk.
  flatarm::cli::ignore_file_size_signal();
  return flatarm::cli::run(argc, argv, std::cout, std::cerr);
}
