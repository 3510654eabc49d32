#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace floorcue::cli {

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFindings = 1;  // findings or failed checks
inline constexpr int kExitUsage = 2;     // usage or I/O errors

// A subcommand registers its options on `app` and sets `run` to what it does. `run` returns
// the exit code; a floorcue::Error escaping it is printed as one line and exits 2.
using Runner = std::function<int()>;
using Register = void (*)(CLI::App& app, Runner& run);

// Each cli/<name>_cmd.cpp registers itself at static-initialisation time:
//   FLOORCUE_COMMAND(20, register_info);
// `order` sorts the subcommands in --help. floorcue_cli_lib is an OBJECT library, so no
// registration is dropped by the linker.
struct CommandRegistration {
  CommandRegistration(int order, Register add);
};
#define FLOORCUE_COMMAND(order, fn) \
  static const ::floorcue::cli::CommandRegistration floorcue_command_registration_##fn { order, fn }

// Runs the CLI on argv; returns the process exit code (tests call this directly).
int run_cli(int argc, const char* const* argv);

}  // namespace floorcue::cli
