#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sph/pvd_series.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using fsi_test::read_text;
using fsi_test::TempDir;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PvdSeries, ValidAfterConstructionAndEveryAdd) {
  TempDir dir;
  const fs::path file = dir.path() / "out" / "plate.pvd";
  sph::PvdSeries series(file);
  std::string xml = read_text(file);
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_NE(xml.find("type=\"Collection\""), std::string::npos);
  EXPECT_EQ(count(xml, "<DataSet"), 0u);
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);

  series.add(0.0, "vtk/plate_00000.vtp");
  xml = read_text(file);
  EXPECT_EQ(count(xml, "<DataSet"), 1u);
  EXPECT_NE(xml.find("timestep=\"0\""), std::string::npos);
  EXPECT_NE(xml.find("file=\"vtk/plate_00000.vtp\""), std::string::npos);

  series.add(0.1, fs::path("vtk") / "plate_00001.vtp");
  series.add(0.30000000000000004, "vtk/plate_00002.vtp");
  xml = read_text(file);
  EXPECT_EQ(series.size(), 3u);
  EXPECT_EQ(xml, series.document());
  EXPECT_EQ(count(xml, "<DataSet"), 3u);
  EXPECT_EQ(count(xml, "/>"), 3u);  // every DataSet is self-closed
  EXPECT_NE(xml.find("timestep=\"0.1\""), std::string::npos);
  // Times round-trip exactly: neighbouring outputs never collapse to the same timestep.
  EXPECT_NE(xml.find("timestep=\"0.30000000000000004\""), std::string::npos);
  EXPECT_LT(xml.find("plate_00001"), xml.find("plate_00002"));
  EXPECT_EQ(count(xml, "<Collection>"), 1u);
  EXPECT_EQ(count(xml, "</Collection>"), 1u);
  EXPECT_FALSE(fs::exists(fs::path(file.string() + ".tmp")));
}

TEST(PvdSeries, EscapesFileNames) {
  TempDir dir;
  sph::PvdSeries series(dir.path() / "a.pvd");
  series.add(1.0, "vtk/a&b.vtp");
  EXPECT_NE(series.document().find("file=\"vtk/a&amp;b.vtp\""), std::string::npos);
}

}  // namespace
