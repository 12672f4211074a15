// Standalone restart: a solver killed with SIGKILL after its first checkpoint and resumed with
// --resume writes probe files byte-identical to an uninterrupted run of the same scene, build
// and thread count (1 thread: a parallel reduction's order is the only thing that would differ
// between two runs otherwise). A resume with a changed scene, or from a damaged checkpoint, is
// refused with exit code 2 and a message naming the checkpoint.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "restart/restart_support.hpp"

namespace {

using namespace fsi_test;

std::string solver_command(const std::string& solver, const std::string& scene,
                           const std::filesystem::path& out, const std::vector<std::string>& sets) {
  std::string cmd =
      binary(solver) + " --scene " + scene + " --out " + out.string() + " --quiet --threads 1";
  for (const auto& s : sets) cmd += " --set '" + s + "'";
  return cmd;
}

nlohmann::json summary_of(const std::filesystem::path& out) {
  return nlohmann::json::parse(read_text(out / "summary.json"));
}

// Runs `scene` uninterrupted and killed-then-resumed; expects identical probe files.
void expect_bit_identical_resume(const std::string& solver, const std::string& scene,
                                 const std::vector<std::string>& sets,
                                 const std::filesystem::path& reference,
                                 const std::filesystem::path& resumed) {
  const auto full = run_command(solver_command(solver, scene, reference, sets));
  ASSERT_EQ(full.exit_code, 0) << full.output;

  const std::string cmd = solver_command(solver, scene, resumed, sets);
  const KilledRun killed = kill_after_checkpoint(
      cmd, sph_checkpoint(resumed, solver == "fluid_solver" ? "fluid" : "solid", 1),
      resumed.parent_path() / "killed.log");
  ASSERT_TRUE(killed.killed) << "the run ended before its first checkpoint";
  EXPECT_EQ(summary_of(resumed)["status"], "running");  // killed: nothing else was written

  const auto resume = run_command(cmd + " --resume");
  ASSERT_EQ(resume.exit_code, 0) << resume.output;
  EXPECT_EQ(summary_of(resumed)["status"], "completed");
  const auto names = file_names(reference / "probes");
  ASSERT_EQ(names, file_names(resumed / "probes"));
  for (const auto& name : names)
    EXPECT_EQ(read_text(reference / "probes" / name), read_text(resumed / "probes" / name))
        << name << " differs after the resume";
}

// Dam break at dx = 10 mm to 0.3 s (420 particles), checkpoints every 0.05 s.
const std::vector<std::string> kFluidSets = {
    "resolution.dx=0.01", "time.end=0.3", "time.output_interval=0.1", "time.probe_interval=0.002",
    "time.checkpoint_interval=0.05"};

TEST(StandaloneRestart, FluidKilledAndResumedWritesIdenticalProbes) {
  TempDir dir("restart_fluid");
  expect_bit_identical_resume("fluid_solver", config("dambreak.yaml"), kFluidSets,
                              dir.path() / "full", dir.path() / "resumed");
}

// A channel with an inlet and an outlet (configs/channel_poiseuille.yaml, dx = H/20: 900 fluid
// particles), to 3 s with checkpoints every 0.5 s: the particle count changes before and after
// the checkpoint (the inlet emits and the outlet removes from t ~ 0.3 s on), so the resumed run
// must carry the buffers' state (open_boundary_checkpoint.hpp) to write the same probes (the
// mass probe's count among them) and end with the same emitted and removed counters.
TEST(StandaloneRestart, FluidWithInletAndOutletKilledAndResumedWritesIdenticalProbes) {
  TempDir dir("restart_open");
  const std::vector<std::string> sets = {"time.end=3.0", "time.output_interval=1.5",
                                         "time.checkpoint_interval=0.5"};
  expect_bit_identical_resume("fluid_solver", config("channel_poiseuille.yaml"), sets,
                              dir.path() / "full", dir.path() / "resumed");
  const auto resumed = summary_of(dir.path() / "resumed")["effects"];
  const auto full = summary_of(dir.path() / "full")["effects"];
  EXPECT_GT(full["inlet inflow"]["emitted"].get<double>(), 0.0);
  EXPECT_GT(full["outlet outflow"]["removed"].get<double>(), 0.0);
  EXPECT_EQ(resumed["inlet inflow"], full["inlet inflow"]);
  EXPECT_EQ(resumed["outlet outflow"], full["outlet outflow"]);
}

// Non-reflecting inlet and outlet (tests/fluid/scenes/acoustic_channel.yaml, 1,100 particles)
// killed while the inlet's pressure front crosses the channel: each boundary's entering invariant
// and the inlet's velocity offset are state between steps, so the resumed run must restore them
// to write the same probes.
TEST(StandaloneRestart, NonReflectingBuffersKilledAndResumedWriteIdenticalProbes) {
  TempDir dir("restart_non_reflecting");
  const std::vector<std::string> sets = {"time.end=0.5", "time.output_interval=0.25",
                                         "time.checkpoint_interval=0.15",
                                         "inlets.0.non_reflecting.relaxation_time=2.0",
                                         "outlets.0.non_reflecting.relaxation_time=2.0"};
  expect_bit_identical_resume("fluid_solver", test_scene("fluid/scenes/acoustic_channel.yaml"),
                              sets, dir.path() / "full", dir.path() / "resumed");
  const auto full = summary_of(dir.path() / "full")["effects"];
  EXPECT_GT(full["inlet inflow"]["emitted"].get<double>(), 0.0);
  EXPECT_EQ(summary_of(dir.path() / "resumed")["effects"], full);
}

// The struck notched beam (plasticity, fracture, contact) at the coarse lattice of
// tests/solid/test_notched_beam.cpp, to 0.5 ms: chains break after the checkpoint at 0.2 ms, so
// the resumed part carries damage, broken chains and contact lists over the restart.
TEST(StandaloneRestart, SolidWithFractureKilledAndResumedWritesIdenticalProbes) {
  TempDir dir("restart_solid");
  const std::vector<std::string> sets = {
      "resolution.dx=0.000635", "time.end=0.0005", "time.output_interval=0.00025",
      "time.probe_interval=0.00001", "time.checkpoint_interval=0.0002"};
  expect_bit_identical_resume("solid_solver", config("notched_beam_scheme4.yaml"), sets,
                              dir.path() / "full", dir.path() / "resumed");
  const auto summary = summary_of(dir.path() / "resumed");
  EXPECT_GT(summary["chains"]["beam"]["broken"].get<double>(), 0.0);  // it did fracture
  EXPECT_EQ(summary["chains"], summary_of(dir.path() / "full")["chains"]);
}

TEST(StandaloneRestart, ResumeWithAChangedSceneIsRefused) {
  TempDir dir("restart_changed");
  const auto out = dir.path() / "run";
  const auto run = run_command(
      solver_command("fluid_solver", config("dambreak.yaml"), out,
                     {"resolution.dx=0.01", "time.end=0.06", "time.checkpoint_interval=0.03"}));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto changed = run_command(
      solver_command("fluid_solver", config("dambreak.yaml"), out,
                     {"resolution.dx=0.01", "time.end=0.07", "time.checkpoint_interval=0.03"}) +
      " --resume");
  EXPECT_EQ(changed.exit_code, 2) << changed.output;
  EXPECT_NE(changed.output.find("written for another scene"), std::string::npos) << changed.output;
}

TEST(StandaloneRestart, DamagedOrMissingCheckpointIsRefused) {
  TempDir dir("restart_damaged");
  const auto out = dir.path() / "run";
  const std::vector<std::string> sets = {"resolution.dx=0.01", "time.end=0.06",
                                         "time.checkpoint_interval=0.03"};
  const std::string cmd = solver_command("fluid_solver", config("dambreak.yaml"), out, sets);
  const auto none = run_command(cmd + " --resume");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("no fluid checkpoint"), std::string::npos) << none.output;

  ASSERT_EQ(run_command(cmd).exit_code, 0);
  const auto file = sph_checkpoint(out, "fluid", 1);
  std::string bytes = read_text(file);
  { std::ofstream(file, std::ios::binary) << bytes.substr(0, bytes.size() - 100); }
  const auto truncated = run_command(cmd + " --resume-number 1 --resume");
  EXPECT_EQ(truncated.exit_code, 2);
  EXPECT_NE(truncated.output.find("corrupted or truncated"), std::string::npos) << truncated.output;
  bytes[bytes.size() / 3] ^= 0x01;
  { std::ofstream(file, std::ios::binary) << bytes; }
  const auto flipped = run_command(cmd + " --resume-number 1 --resume");
  EXPECT_EQ(flipped.exit_code, 2);
  EXPECT_NE(flipped.output.find("checksum mismatch"), std::string::npos) << flipped.output;
  EXPECT_NE(flipped.output.find(file.filename().string()), std::string::npos);
}

}  // namespace
