// Subcommand registry. Each cmd_<name>.cpp defines a function that adds its subcommand to the
// app and registers it with GF_REGISTER_COMMAND; the callback stores the exit code in `rc`.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace gf::cli {

using CommandSetup = std::function<void(CLI::App& app, int& rc)>;

bool addCommand(const std::string& name, CommandSetup setup);
void registerAll(CLI::App& app, int& rc);

}  // namespace gf::cli

#define GF_REGISTER_COMMAND(name, fn) \
  static const bool gf_registered_##name = ::gf::cli::addCommand(#name, fn)
