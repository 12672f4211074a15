#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sph/probe_csv.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using fsi_test::read_text;
using fsi_test::TempDir;

TEST(ProbeCsv, HeaderAndRowsAreVisibleWhileWriterIsAlive) {
  TempDir dir;
  const fs::path file = dir.path() / "probes" / "tip.csv";
  sph::ProbeCsv csv(file, {"ux", "uy"});
  EXPECT_EQ(read_text(file), "t,ux,uy\n");

  csv.write(0.0, {1.0, -2.5});
  EXPECT_EQ(read_text(file), "t,ux,uy\n0,1,-2.5\n");

  csv.write(0.1, {1.0 / 3.0, 1e-300});
  const std::string text = read_text(file);
  EXPECT_EQ(text, "t,ux,uy\n0,1,-2.5\n0.1,0.3333333333333333,1e-300\n");
}

TEST(ProbeCsv, ValuesRoundTripExactly) {
  TempDir dir;
  const fs::path file = dir.path() / "p.csv";
  const std::vector<double> values = {1.0 / 7.0, 6.02214076e23, -1.2345678901234567e-8};
  {
    sph::ProbeCsv csv(file, {"a", "b", "c"});
    csv.write(1.0 / 3.0, values);
  }
  std::istringstream in(read_text(file));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::istringstream cells(row);
  std::string cell;
  std::getline(cells, cell, ',');
  EXPECT_EQ(std::stod(cell), 1.0 / 3.0);
  for (double v : values) {
    std::getline(cells, cell, ',');
    EXPECT_EQ(std::stod(cell), v);
  }
}

TEST(ProbeCsv, RejectsWrongRowSizeAndBadColumns) {
  TempDir dir;
  sph::ProbeCsv csv(dir.path() / "p.csv", {"a"});
  EXPECT_THROW(csv.write(0.0, {}), std::invalid_argument);
  EXPECT_THROW(csv.write(0.0, {1.0, 2.0}), std::invalid_argument);
  EXPECT_EQ(read_text(dir.path() / "p.csv"), "t,a\n");
  EXPECT_THROW(sph::ProbeCsv(dir.path() / "q.csv", {"a,b"}), std::invalid_argument);
  EXPECT_THROW(sph::ProbeCsv(dir.path() / "q.csv", {""}), std::invalid_argument);
}

TEST(ProbeCsv, UnopenableFileNamesPath) {
  TempDir dir;
  const fs::path blocker = dir.path() / "not_a_dir";
  std::ofstream(blocker) << "x";
  try {
    sph::ProbeCsv csv(blocker / "p.csv", {"a"});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not_a_dir"), std::string::npos) << e.what();
  }
}

}  // namespace
