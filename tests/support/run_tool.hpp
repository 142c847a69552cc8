// Runs one of our command-line tools from a test and captures its exit status, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace shipsim::testing {

struct ToolRun {
  int status = -1;
  std::string out, err;
};

// `command` is a shell command line; stderr goes through a file unique to this process and call.
inline ToolRun run_tool(const std::string& command) {
  static int calls = 0;
  const std::string err_file = ::testing::TempDir() + "shipsim_tool_" + std::to_string(getpid()) +
                               "_" + std::to_string(++calls) + ".txt";
  const std::string cmd = command + " 2> " + err_file;
  ToolRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("popen failed: " + cmd);
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int s = pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  std::ifstream e(err_file);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  std::remove(err_file.c_str());
  return r;
}

}  // namespace shipsim::testing
