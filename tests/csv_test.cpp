// The data CSV reader: provenance lines, header, WebPlotDigitizer exports, and broken files.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "framework/csv.hpp"

using wp::validation::parse_csv;

TEST(Csv, ReadsProvenanceHeaderAndRows) {
  const auto t = parse_csv("# source: a paper\n# units: SI\nx_m,F_N\n1,2\n3, 4.5\n\n", "t.csv");
  ASSERT_EQ(t.provenance.size(), 2u);
  EXPECT_EQ(t.provenance[0], "source: a paper");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.column("F_N").values[1], 4.5);
}

TEST(Csv, AcceptsHeaderlessWebPlotDigitizerExport) {
  const auto t = parse_csv("0.01,1.5\r\n0.02,1.2\r\n", "wpd.csv");
  EXPECT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0].name, "column1");
  EXPECT_DOUBLE_EQ(t.columns[1].values[0], 1.5);
}

TEST(Csv, RaggedRowNamesFileAndLine) {
  try {
    parse_csv("x,y\n1,2\n3\n", "data/a.csv");
    FAIL();
  } catch (const wp::core::DataFileError& e) {
    EXPECT_STREQ(e.what(), "data/a.csv:3: row has 1 cells, header has 2");
  }
}

TEST(Csv, BrokenHeaderAndBadCellsAreErrors) {
  EXPECT_THROW(parse_csv("x,,y\n1,2,3\n", "h.csv"), wp::core::DataFileError);
  EXPECT_THROW(parse_csv("x,x\n1,2\n", "h.csv"), wp::core::DataFileError);
  EXPECT_THROW(parse_csv("x,y\n1,abc\n", "h.csv"), wp::core::DataFileError);
  EXPECT_THROW(parse_csv("x,y\n", "h.csv"), wp::core::DataFileError);
  EXPECT_THROW(parse_csv("", "h.csv"), wp::core::DataFileError);
  EXPECT_THROW(parse_csv("x,y\n1,nan(\n", "h.csv"), wp::core::DataFileError);
}
