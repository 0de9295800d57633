// Runs the built `rebdyn` binary as a user would, for the end-to-end CLI tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace rebdyn_cli_test {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr
};

// `rebdyn ARGS 2>&1`: its exit code and everything it printed.
inline Result RunRebdyn(const std::string& args) {
  const std::string cmd = std::string(REBDYN_BINARY_DIR) + "/rebdyn " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace rebdyn_cli_test
