// `fsi study` end to end, through the fsi binary and the fluid solver, on the hydrostatic tank
// at spacings coarse enough for CI (each point well under a second of simulation work).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_solver.hpp"
#include "support/temp_dir.hpp"

namespace {

using fsi_test::binary;
using fsi_test::config;
using fsi_test::read_text;
using fsi_test::run_command;

bool fsi_built() {
  return std::filesystem::exists(binary("fsi")) && std::filesystem::exists(binary("fluid_solver"));
}

// Floor pressure at t in [0.05, 0.1] against rho g H = 1000 * 9.81 * 0.3 = 2943 Pa.
const std::string kMetric =
    "--metric '{name: p_floor, type: mean, probe: floor_pressure, column: p, "
    "interval: [0.05, 0.1], exact: 2943, relative: true}'";

std::string study_command(const std::filesystem::path& out, const std::string& dx,
                          const std::string& extra = "") {
  return binary("fsi") + " study " + config("hydrostatic.yaml") + " --sweep resolution.dx=" + dx +
         " --set time.end=0.1 --set time.output_interval=0.05 " + kMetric +
         " --jobs 1 --threads 1 --out " + out.string() + " " + extra;
}

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    // RFC 4180 cells: a quoted cell may hold commas, "" is a quote.
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (line[i] == '"') {
        quoted = !quoted;
      } else if (line[i] == ',' && !quoted) {
        cells.emplace_back();
      } else {
        cells.back() += line[i];
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

bool is_png(const std::filesystem::path& file) {
  const std::string head = read_text(file).substr(0, 8);
  return head == "\x89PNG\r\n\x1a\n";
}

TEST(StudyRun, TwoPointStudyWritesItsOutputsAndResumesWithoutRerunning) {
  if (!fsi_built()) GTEST_SKIP() << "fsi or fluid_solver not built";
  fsi_test::TempDir dir("study_run");
  const auto out = dir.path() / "study";
  const auto first = run_command(study_command(out, "0.04,0.02"));
  ASSERT_EQ(first.exit_code, 0) << first.output;

  const auto rows = csv_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> header{"point",         "status", "resolution.dx", "p_floor",
                                        "p_floor_error", "wall_s", "cpu_s",         "peak_rss_mb",
                                        "particles",     "steps",  "reason"};
  EXPECT_EQ(rows[0], header);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size());
    EXPECT_EQ(rows[i][1], "completed");
    // Every cost figure is there and positive; the error is a relative error.
    for (std::size_t c = 5; c <= 9; ++c) EXPECT_GT(std::stod(rows[i][c]), 0.0) << header[c];
    const double p = std::stod(rows[i][3]);
    EXPECT_NEAR(std::stod(rows[i][4]), std::abs(p - 2943.0) / 2943.0, 1e-12);
  }
  // Finer spacing, more particles (the tank's 0.4 x 0.3 m column: 4x for half the spacing,
  // plus walls).
  EXPECT_GT(std::stod(rows[2][8]), 3.0 * std::stod(rows[1][8]));

  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("| point | resolution.dx | p_floor | p_floor_error | wall [s]"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("| dx0.02 | 0.02 |"), std::string::npos) << report;
  EXPECT_NE(report.find("needs three spacings"), std::string::npos) << report;
  EXPECT_TRUE(is_png(out / "pareto.png"));
  EXPECT_TRUE(is_png(out / "convergence.png"));
  const auto json = nlohmann::json::parse(read_text(out / "results.json"));
  ASSERT_EQ(json["points"].size(), 2u);
  ASSERT_EQ(json["cost_laws"].size(), 1u);
  // The cost law through two points is the line through them in log-log: its exponent follows
  // from the table's wall times and particle counts (the times themselves are the machine's,
  // and on a loaded one the finer run can even be the quicker: not asserted).
  const auto& law = json["cost_laws"][0]["wall_vs_particles"];
  const double expected_exponent = std::log(std::stod(rows[2][5]) / std::stod(rows[1][5])) /
                                   std::log(std::stod(rows[2][8]) / std::stod(rows[1][8]));
  EXPECT_EQ(law["points"].get<int>(), 2);
  EXPECT_NEAR(law["exponent"].get<double>(), expected_exponent, 1e-3);

  // Each point is an ordinary run with the command beside it.
  const auto point = out / "points" / "dx0.02";
  EXPECT_TRUE(std::filesystem::exists(point / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(point / "probes" / "floor_pressure.csv"));
  const std::string command = read_text(point / "command.txt");
  EXPECT_NE(command.find(" run "), std::string::npos);
  EXPECT_NE(command.find("--set resolution.dx=0.02"), std::string::npos);

  // Without --resume an existing study is not overwritten.
  EXPECT_EQ(run_command(study_command(out, "0.04,0.02")).exit_code, 2);

  // --resume reruns nothing that finished: the summaries are untouched; a new point runs.
  const auto stamp = std::filesystem::last_write_time(point / "summary.json");
  const auto resumed = run_command(study_command(out, "0.04,0.02,0.03", "--resume"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("3 points, 2 already finished"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(std::filesystem::last_write_time(point / "summary.json"), stamp);
  EXPECT_EQ(csv_rows(out / "results.csv").size(), 4u);
  EXPECT_TRUE(std::filesystem::exists(out / "points" / "dx0.03" / "summary.json"));

  // A point without its record (the study was killed while it ran) is run again, alone.
  std::filesystem::remove(out / "points" / "dx0.04" / "study_point.json");
  const auto again = run_command(study_command(out, "0.04,0.02,0.03", "--resume --no-plots"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("3 points, 2 already finished"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("[3/3] dx0.04 completed"), std::string::npos) << again.output;
  EXPECT_EQ(std::filesystem::last_write_time(point / "summary.json"), stamp);
}

// A point whose run fails is a row with its reason; the study goes on and exits 1.
TEST(StudyRun, FailingPointIsRecordedAsFailed) {
  if (!fsi_built()) GTEST_SKIP() << "fsi or fluid_solver not built";
  fsi_test::TempDir dir("study_fail");
  const auto out = dir.path() / "study";
  // The first point passes `fsi check`; the second has a negative density, which the fluid
  // solver rejects as bad input when its run starts.
  const auto r =
      run_command(study_command(out, "0.04", "--sweep fluids[0].density=1000,-1000 --no-plots"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto rows = csv_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][1], "completed");
  EXPECT_EQ(rows[2][1], "failed");
  EXPECT_NE(rows[2].back().find("bad input"), std::string::npos) << rows[2].back();
  ASSERT_EQ(rows[0][4], "p_floor");
  EXPECT_EQ(rows[2][4], "");  // no metric for a failed point
  const auto record =
      nlohmann::json::parse(read_text(out / "points" / "dx0.04_density-1000" / "study_point.json"));
  EXPECT_EQ(record["status"], "failed");
}

// A point that outlives --timeout is stopped (with the solver it started) and recorded.
TEST(StudyRun, TimeoutStopsAPointAndRecordsIt) {
  if (!fsi_built()) GTEST_SKIP() << "fsi or fluid_solver not built";
  fsi_test::TempDir dir("study_timeout");
  const auto out = dir.path() / "study";
  // 2 s of simulated time at dx = 0.01 takes several wall seconds; the timeout is 1 s.
  const auto r = run_command(
      binary("fsi") + " study " + config("hydrostatic.yaml") +
      " --sweep resolution.dx=0.01 --threads 1 --timeout 1 --no-plots --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto rows = csv_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][1], "timed_out");
  EXPECT_NE(rows[1].back().find("timeout of 1 s"), std::string::npos) << rows[1].back();
  // "[p]oints" matches the path but not this pgrep's own command line.
  EXPECT_EQ(run_command("pgrep -f '" + out.string() + "/[p]oints'").exit_code, 1)
      << "a solver of the stopped point is still running";
}

// Bad input is exit 2 with the place named, before anything runs.
TEST(StudyRun, BadInputExitsTwo) {
  if (!fsi_built()) GTEST_SKIP() << "fsi or fluid_solver not built";
  fsi_test::TempDir dir("study_bad");
  const auto file = dir.path() / "bad.yaml";
  std::ofstream(file) << "study: bad\nscene: " << config("hydrostatic.yaml")
                      << "\nsweep: {resolution.dx: [0.04]}\ntimeuot: 5\n";
  const auto r = run_command(binary("fsi") + " study " + file.string() + " --out " +
                             (dir.path() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:4:1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("timeout"), std::string::npos) << r.output;
  // A misspelt scene key reaches `fsi check`, which names it.
  const auto key = run_command(binary("fsi") + " study " + config("hydrostatic.yaml") +
                               " --sweep resolution.dxx=0.04 --out " + (dir.path() / "k").string());
  EXPECT_EQ(key.exit_code, 2) << key.output;
  EXPECT_NE(key.output.find("dxx"), std::string::npos) << key.output;
  const auto target = run_command(study_command(dir.path() / "t", "0.04", "--target 'p_flor<=1'"));
  EXPECT_EQ(target.exit_code, 2) << target.output;
  EXPECT_NE(target.output.find("did you mean 'p_floor'"), std::string::npos) << target.output;
  const auto cores =
      run_command(binary("fsi") + " study " + config("hydrostatic.yaml") +
                  " --sweep resolution.dx=0.04 --jobs 64 --out " + (dir.path() / "c").string());
  EXPECT_EQ(cores.exit_code, 2) << cores.output;
  EXPECT_NE(cores.output.find("exceeds the"), std::string::npos) << cores.output;
}

}  // namespace
