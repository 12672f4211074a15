// Runs a fluid scene standalone: the dual-criteria time loop, output and summary.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fluid {

struct RunOptions {
  std::filesystem::path scene;
  std::filesystem::path out;
  std::vector<std::string> overrides;  // --set key.path=value
  int threads = 0;                     // 0: all cores
  bool progress = true;
  bool check_only = false;        // --check: validate the scene, run nothing
  std::string coupling_endpoint;  // --coupling: run as the fluid participant of a broker
  std::string run_token;          // --run-token
};

// Exit codes: 0 completed, 1 aborted (numerical failure, interrupted, I/O), 2 bad input.
int run_fluid_scene(const RunOptions& options);

}  // namespace fluid
