// talus: dry and immersed flows of elongated grains. Thin main; see cli.cpp.
#include "app/cli.hpp"

int main(int argc, char** argv) { return talus::cli_main(argc, argv); }
