#include "cli/commands.hpp"

int main(int argc, char** argv) { return floorcue::cli::run_cli(argc, argv); }
