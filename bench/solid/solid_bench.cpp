// solid_bench: throughput of the TLSPH solver on 1 and 2 threads, memory per particle, the
// threading overhead on a small body, and the ice beam's accuracy against wall time over
// loading-time scales. Prints numbers; never asserts on time.
//
// Every case runs a real scene through solid_solver's run loop (output included, at the
// scenes' own intervals) and reads its summary.json, so the numbers are what a user gets.
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "solid_solver/parallel_for.hpp"
#include "solid_solver/solid_run.hpp"
#include "support/probe_table.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scene_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return fs::path(FSI_SOURCE_DIR) / name;
  return fs::path(FSI_SOURCE_DIR) / "configs" / name;
}

nlohmann::json run(const std::string& scene, const fs::path& out, int threads,
                   std::vector<std::string> overrides) {
  fs::remove_all(out);
  solid::RunOptions options;
  options.scene = scene_path(scene);
  options.out = out;
  options.threads = threads;
  options.overrides = std::move(overrides);
  options.progress = false;
  const int code = solid::run_solid_scene(options);
  std::ifstream in(out / "summary.json");
  nlohmann::json summary = nlohmann::json::parse(in);
  summary["exit_code"] = code;
  return summary;
}

using fsi_test::read_csv;

// CPU seconds (user + sys) this process has used; the runs are in-process, so differences
// around a run are its CPU time (all its threads).
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double particles(const nlohmann::json& summary) {
  double n = 0.0;
  for (const auto& [name, count] : summary["particles"].items()) n += count.get<double>();
  return n;
}

void throughput(const std::string& label, const std::string& scene,
                const std::vector<std::string>& overrides, const fs::path& work, int repeat,
                const std::string& only) {
  if (label.find(only) == std::string::npos) return;
  double rate[3] = {0.0, 0.0, 0.0}, cpu_rate[3] = {0.0, 0.0, 0.0};
  double bytes = 0.0, n = 0.0;
  std::string directory = label;  // a file-name-safe version of the label
  for (char& c : directory)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  std::vector<double> rates[3], cpu_rates[3];
  for (int r = 0; r < repeat; ++r)
    for (int threads : {1, 2}) {  // alternating, so that a change of load hits both
      const double cpu_before = cpu_seconds();
      const auto summary =
          run(scene, work / (directory + "_" + std::to_string(threads)), threads, overrides);
      const double cpu = cpu_seconds() - cpu_before;
      const double per_wall = summary["performance"]["solid_particle_steps_per_second"];
      rates[threads].push_back(per_wall);
      cpu_rates[threads].push_back(per_wall * summary["wall_seconds"].get<double>() / cpu);
      bytes = summary["performance"]["storage_bytes_per_particle"].get<double>() +
              summary["performance"]["reference_pair_bytes_per_particle"].get<double>();
      n = particles(summary);
    }
  for (int threads : {1, 2}) {
    rate[threads] = median(rates[threads]);
    cpu_rate[threads] = median(cpu_rates[threads]);
  }
  std::printf(
      "%-34s %7.0f particles  1 thread %6.2f M (%5.2f M/CPU s)  2 threads %6.2f M (%5.2f M/CPU "
      "s) particle-steps/s  (x%.2f)  %.0f B/particle (fields + pairs)\n",
      label.c_str(), n, rate[1] / 1e6, cpu_rate[1] / 1e6, rate[2] / 1e6, cpu_rate[2] / 1e6,
      rate[2] / rate[1], bytes);
}

// First time the beam has broken chains: the mid-span deflection and loader force then.
void ice_beam(double scale, const fs::path& work, int threads) {
  char name[64];
  std::snprintf(name, sizeof name, "ice_scale_%g", scale);
  const fs::path out = work / name;
  char setting[64];
  std::snprintf(setting, sizeof setting, "parameters.loading_time_scale=%g", scale);
  const double cpu_before = cpu_seconds();
  const auto summary = run("ice_beam.yaml", out, threads, {setting});
  const double cpu = cpu_seconds() - cpu_before;
  const auto midspan = read_csv(out / "probes" / "midspan.csv");
  const auto chains = read_csv(out / "probes" / "chains.csv");
  double failure_time = NAN, deflection = NAN, peak_force = 0.0;
  for (std::size_t k = 0; k < chains.at("t").size(); ++k) {
    peak_force = std::max(peak_force, midspan.at("fy")[k]);
    if (chains.at("broken")[k] > 0.0) {
      failure_time = chains.at("t")[k];
      deflection = -midspan.at("uy")[k];
      break;
    }
  }
  std::printf(
      "ice beam S = %-5g  steps %8.0f  wall %7.1f s  CPU %7.1f s  failure at t = %.4f s "
      "(x S = %.3f s)  deflection %.3f mm  peak loader force %.2f kN/m\n",
      scale, summary["steps"]["solid"].get<double>(), summary["wall_seconds"].get<double>(), cpu,
      failure_time, failure_time * scale, 1e3 * deflection, peak_force / 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"solid_bench: TLSPH throughput and ice-beam accuracy against wall time"};
  std::vector<double> scales = {100, 30, 10};
  std::string work = (fs::temp_directory_path() / "fsi_solid_bench").string();
  bool skip_ice = false, skip_throughput = false;
  std::string only;  // throughput cases whose label contains this
  int repeat = 1, ice_threads = 2;
  std::size_t serial_threshold = solid::loop_policy().serial_threshold;
  std::size_t grain = solid::loop_policy().grain_size;
  app.add_option("--serial-threshold", serial_threshold,
                 "bodies below this many particles run their loops serially")
      ->capture_default_str();
  app.add_option("--grain", grain, "particles per parallel chunk")->capture_default_str();
  app.add_option("--ice-scales", scales, "loading-time scales of the ice beam")
      ->capture_default_str();
  app.add_option("--repeat", repeat, "throughput: runs per case and thread count (median)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--ice-threads", ice_threads, "threads of the ice-beam runs")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--work", work, "scratch output directory")->capture_default_str();
  app.add_option("--only", only, "throughput: only the cases whose label contains this text");
  app.add_flag("--skip-ice", skip_ice, "throughput only");
  app.add_flag("--skip-throughput", skip_throughput, "ice beam only");
  CLI11_PARSE(app, argc, argv);
  solid::loop_policy().serial_threshold = serial_threshold;
  solid::loop_policy().grain_size = grain;
  std::printf("loop policy: serial below %zu particles, chunks of %zu\n", serial_threshold, grain);

  if (!skip_throughput) {
    std::printf("TLSPH throughput (velocity Verlet step, output at the scene intervals)\n");
    throughput("oscillating plate H/dx=10", "oscillating_plate.yaml", {"time.end=0.2"}, work,
               repeat, only);
    throughput("oscillating plate H/dx=20", "oscillating_plate.yaml",
               {"time.end=0.05", "resolution.dx=0.001"}, work, repeat, only);
    throughput("notched beam scheme 4, dx 0.423 mm", "notched_beam_scheme4.yaml",
               {"time.end=0.00005"}, work, repeat, only);
    // SPHinXsys's oscillating beam (St. Venant-Kirchhoff, no damping, no hourglass control),
    // and the same beam with hourglass control on: the goal of issue 12 item 4 is 14 M
    // particle-steps/s on 2 threads with it.
    throughput("SPHinXsys oscillating beam", "bench/solid/oscillating_beam_sphinxsys.yaml",
               {"time.end=0.2"}, work, repeat, only);
    throughput("SPHinXsys oscillating beam + hourglass control",
               "bench/solid/oscillating_beam_sphinxsys.yaml",
               {"time.end=0.2", "solids[0].effects={hourglass_control: {coefficient: 10}}"}, work,
               repeat, only);
    // A body as small as the dam-break baffle (0.012 x 0.08 m at dx 2.5 mm: 160 particles).
    throughput(
        "small body (baffle-sized, 160)", "oscillating_plate.yaml",
        {"time.end=0.5", "resolution.dx=0.0025",
         "solids[0].shape={box: {lower: [-0.01, -0.006], upper: [0.07, 0.006]}}",
         "solids[0].constraints[0].region={box: {lower: [-0.02, -0.01], upper: [0.0, 0.01]}}",
         "solids[0].initial_velocity.y=0.1*x", "probes[0].point=[0.07, 0.0]"},
        work, repeat, only);
  }
  if (!skip_ice) {
    std::printf(
        "\nIce beam: loading-time scale S against wall time (Euler-Bernoulli with\n"
        "sigma_f = 3 MPa: deflection at failure 0.38 mm, force 16.3 kN/m)\n");
    std::printf("(%d thread%s; CPU = user + sys of this process during the run)\n", ice_threads,
                ice_threads == 1 ? "" : "s");
    for (double scale : scales) ice_beam(scale, work, ice_threads);
  }
  return 0;
}
