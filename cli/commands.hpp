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

// One per file cli/<name>_cmd.cpp.
void register_info(CLI::App& app, Runner& run);
void register_new(CLI::App& app, Runner& run);
void register_fmt(CLI::App& app, Runner& run);
void register_render(CLI::App& app, Runner& run);
void register_import(CLI::App& app, Runner& run);
void register_export(CLI::App& app, Runner& run);
void register_rooms(CLI::App& app, Runner& run);

// Runs the CLI on argv; returns the process exit code (tests call this directly).
int run_cli(int argc, const char* const* argv);

}  // namespace floorcue::cli
