// gimbal::cli::Table on its own: header detection, column resolution, pass-through and the
// output header, against rows written out by hand.

#include <gtest/gtest.h>

#include <string>

#include "table.hpp"

namespace gimbal::cli {
namespace {

TableOptions options(std::vector<std::string> columns, std::vector<std::string> keep = {},
                     bool rest = false, HeaderMode header = HeaderMode::detect) {
  TableOptions o;
  o.columns = std::move(columns);
  o.keep = std::move(keep);
  o.keep_rest = rest;
  o.header = header;
  return o;
}

TEST(Table, DetectsAHeaderOnlyWhenNoFieldIsANumber) {
  std::string error;
  Table a(options({}), 4);
  EXPECT_FALSE(a.start("1, 0, 0, 0", error)) << error;
  EXPECT_TRUE(a.started());
  EXPECT_FALSE(a.fielded());  // plain rows, parse_row as before
  Table b(options({}), 4);
  EXPECT_FALSE(b.start("1 0 0 x", error));  // one bad field: data, which read() reports
  EXPECT_FALSE(b.has_header());
  Table c(options({}), 4);
  EXPECT_TRUE(c.start("qw,qx,qy,qz\r", error)) << error;
  EXPECT_TRUE(c.has_header());
  EXPECT_EQ(c.header_row({"a", "b"}, ','), "a,b\n");
  Table d(options({}, {}, false, HeaderMode::yes), 4);
  EXPECT_TRUE(d.skips("") && !d.skips("# w x y z"));  // the declared header may be a comment
  EXPECT_TRUE(d.start("# w x y z", error)) << error;
  EXPECT_TRUE(d.skips("# a later comment"));
}

TEST(Table, PicksColumnsByNameAndIndexAndKeepsTheRestInFileOrder) {
  std::string error;
  Table t(options({"qx", "qy", "4", "qw"}, {}, true), 4);
  ASSERT_TRUE(t.start("t, qx, qy, qz, qw, frame", error)) << error;
  double v[4];
  RowProblem p;
  ASSERT_TRUE(t.read("0.5, 0.1, 0.2, 0.3, 0.9, \"base, link\"", v, p)) << p.what;
  EXPECT_EQ(v[0], 0.1);
  EXPECT_EQ(v[1], 0.2);
  EXPECT_EQ(v[2], 0.3);
  EXPECT_EQ(v[3], 0.9);
  const auto kept = t.kept_fields();
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].first, "t");
  EXPECT_EQ(kept[0].second, "0.5");
  EXPECT_EQ(kept[1].first, "frame");
  EXPECT_EQ(kept[1].second, "\"base, link\"");  // a quoted comma is no separator
  EXPECT_EQ(t.header_row({"w", "x", "y", "z"}, ','), "t,frame,w,x,y,z\n");
  EXPECT_EQ(t.value_columns(), "columns 2-5 (qx,qy,qz,qw)");
  EXPECT_FALSE(t.read("0.5, 0.1, , 0.3, 0.9, map", v, p));
  EXPECT_EQ(p.column, 3u);
  EXPECT_EQ(p.what, "empty field");
  EXPECT_EQ(t.column_label(p.column), "column 3 (qy)");
  EXPECT_FALSE(t.read("0.5, 0.1, 0.2", v, p));
  EXPECT_EQ(p.what, "3 fields, the header has 6");
}

TEST(Table, ReportsUnknownColumnsAndCounts) {
  std::string error;
  Table a(options({"qx", "qy", "qz", "w"}), 4);
  EXPECT_FALSE(a.start("t qx qy qz qw", error));
  EXPECT_FALSE(a.started());
  EXPECT_EQ(error, "no column \"w\" in the header: t, qx, qy, qz, qw");
  Table b(options({"7", "1", "2", "3"}), 4);
  EXPECT_FALSE(b.start("1 2 3 4 5", error));
  EXPECT_EQ(error, "column 7 does not exist: the input has 5 columns");
  Table c(options({}, {"1"}), 4);  // no --columns: every column not kept
  EXPECT_FALSE(c.start("0.5 1 0 0 0", error)) << error;
  ASSERT_TRUE(c.started()) << error;
  double v[4];
  RowProblem p;
  ASSERT_TRUE(c.read("0.5 1 0 0 0", v, p)) << p.what;
  EXPECT_EQ(v[0], 1.0);
  Table d(options({"1", "2"}), 4);
  EXPECT_FALSE(d.start("1 2 3 4", error));
  EXPECT_EQ(error, "--columns names 2 columns, but 4 numbers are needed");
}

}  // namespace
}  // namespace gimbal::cli
