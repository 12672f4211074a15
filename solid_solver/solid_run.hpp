// Runs a solid scene standalone: the time loop with output, probes and summary.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace solid {

struct RunOptions {
  std::filesystem::path scene;
  std::filesystem::path out;
  std::vector<std::string> overrides;  // --set key.path=value
  int threads = 0;                     // 0: all cores
  bool progress = true;
  bool check_only = false;        // --check: validate the scene, run nothing
  std::string coupling_endpoint;  // --coupling: run as the solid participant (set by fsi)
  std::string run_token;          // --run-token
};

// Exit codes: 0 completed, 1 aborted (NaN, particle left the domain, I/O), 2 bad scene input.
int run_solid_scene(const RunOptions& options);

}  // namespace solid
