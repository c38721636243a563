// proreff: the ProReFF Studio command line. Verbs register themselves from cmd_*.cpp.
#include <iostream>

#include "app/cli.h"

int main(int argc, char** argv) {
    return proreff::app::runCli(argc, argv, std::cerr);
}
