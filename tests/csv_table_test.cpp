// The CSV table reads cells by column name: the same read gives the same column wherever
// the column stands, and a read of a column the table lacks fails with its name.
#include <gtest/gtest.h>

#include "support/csv.h"

namespace solverlab {
namespace {

const std::string ordered = "solver,dt,error\nrk4,0.1,2e-05\neuler,0.1,NA\n";
const std::string reordered = "error,solver,extra,dt\n2e-05,rk4,x,0.1\nNA,euler,y,0.1\n";

TEST(CsvTable, NamedReadFindsItsColumnWhereverItStands) {
  for (const std::string& text : {ordered, reordered}) {
    const CsvTable t = parse_csv(text, "t.csv");
    const auto rows = t.records();
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].text("solver"), "rk4") << text;
    EXPECT_EQ(rows[1].text("solver"), "euler") << text;
    EXPECT_EQ(rows[0].number("error"), 2e-5) << text;
    EXPECT_EQ(rows[0].number("dt"), 0.1) << text;
    EXPECT_EQ(rows[1].text("error"), missing_value) << text;
  }
  EXPECT_EQ(parse_csv(reordered, "t.csv").column_index("dt"), 3u);
}

TEST(CsvTable, MissingColumnThrowsNamingTheFileTheColumnAndThoseThere) {
  CsvTable t = parse_csv(ordered, "t.csv");
  t.name = "convergence-kepler";
  try {
    (void)t.record(t.rows[0]).text("fitted_order");
    FAIL() << "no exception";
  } catch (const MissingColumn& e) {
    EXPECT_STREQ(e.what(), "convergence-kepler.csv has no column 'fitted_order' (columns: solver, dt, error)");
  }
  EXPECT_THROW(t.column_index("Error"), MissingColumn);  // names are exact, case included
  EXPECT_EQ(t.column("fitted_order"), -1);               // the optional read stays quiet
}

TEST(CsvTable, NumberOfATextCellIsAnErrorNamingTheColumn) {
  const CsvTable t = parse_csv(ordered, "t.csv");
  try {
    (void)t.record(t.rows[1]).number("error");  // the missing_value of a failed run
    FAIL() << "no exception";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("column 'error' holds 'NA'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace solverlab
