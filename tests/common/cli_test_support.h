// Helpers for the end-to-end tests that run the `femdem` executable (FEMDEM_CLI, set by
// tests/CMakeLists.txt): a scratch folder under the build tree and the CLI's exit code.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace test {

// <build>/test_scratch/<name>, created if missing (its contents are left as they are).
inline std::filesystem::path cli_scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(FEMDEM_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs `femdem ARGS REDIRECT` through the shell; returns the exit code, -1 if it did not exit.
inline int run_cli(const std::string& args, const std::string& redirect = "> /dev/null 2>&1") {
  const std::string cmd = std::string(FEMDEM_CLI) + " " + args + " " + redirect;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline nlohmann::json read_json_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace test
