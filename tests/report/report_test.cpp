// The report's data handling: CSV as tilth writes it (quotes, a row cut by a killed run,
// a malformed row named by line), thinning that keeps every peak, and the fold of a
// signal over a crank's turns against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "report/csv.h"
#include "report/page.h"
#include "report/series.h"
#include "support/scene_fixture.h"

namespace tilth::report {
namespace {

using testing::TempDir;

TEST(ReportCsv, QuotedFieldsAndACutLastRow) {
  TempDir dir;
  const std::string p =
      dir.write("a.csv", "run,message\n000,\"stopped, at \"\"t\"\"\nline 2\"\n001,ok\n002,cu");
  const CsvTable t = read_csv(p);
  ASSERT_EQ(t.rows.size(), 2u);  // the unfinished last row is dropped
  EXPECT_EQ(t.rows[0][1], "stopped, at \"t\"\nline 2");
  EXPECT_EQ(t.rows[1][0], "001");
  EXPECT_EQ(*t.column("message"), 1u);
  EXPECT_FALSE(t.column("wall_s").has_value());
}

TEST(ReportCsv, AShortRowIsRefusedWithItsLine) {
  TempDir dir;
  const std::string p = dir.write("log.csv", "t,x\n0,1\n0.1\n");
  try {
    read_csv(p);
    FAIL() << "a row of one field under a header of two was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("1 fields, the header has 2"), std::string::npos)
        << e.what();
  }
  const std::string q = dir.write("log2.csv", "t,x\n0,1\n0.1,abc\n");
  EXPECT_THROW(numeric_columns(read_csv(q), q), InputError);
}

TEST(ReportSeries, ThinningKeepsEveryBucketsExtremesAndTheEnds) {
  std::vector<double> x, y;
  for (int i = 0; i < 100000; ++i) {
    x.push_back(i * 1e-3);
    y.push_back(std::sin(i * 1e-3 * 7.0));
  }
  y[31234] = 50.0;  // a one-sample peak
  y[77777] = -40.0;
  const XY t = min_max_thin(x, y, 500);
  EXPECT_LE(t.x.size(), 1002u);
  EXPECT_EQ(t.x.front(), 0.0);
  EXPECT_EQ(t.x.back(), x.back());
  EXPECT_EQ(*std::max_element(t.y.begin(), t.y.end()), 50.0);
  EXPECT_EQ(*std::min_element(t.y.begin(), t.y.end()), -40.0);
  EXPECT_TRUE(std::is_sorted(t.x.begin(), t.x.end()));
  // A short series comes back whole.
  const XY whole = min_max_thin({0, 1, 2}, {5, 6, 7}, 500);
  EXPECT_EQ(whole.y, (std::vector<double>{5, 6, 7}));
}

TEST(ReportSeries, FoldByAngleGivesTheSignalOfOneTurn) {
  // Torque = 10 sin(theta) + 2, theta = omega t, sampled finely over 5.5 turns; rows before
  // t = 1 s are a start-up (+100) that must not count.
  const double omega = 2.0 * std::numbers::pi;  // 1 turn per second
  std::vector<double> t, a, v;
  for (int i = 0; i <= 65000; ++i) {
    const double ti = i * 1e-4;
    t.push_back(ti);
    a.push_back(omega * ti);
    v.push_back(10.0 * std::sin(omega * ti) + 2.0 + (ti < 1.0 ? 100.0 : 0.0));
  }
  const CrankCycle c = fold_by_angle(t, a, v, 1.0, 72);
  ASSERT_EQ(c.mean.size(), 72u);
  EXPECT_NEAR(c.turns, 5.5, 1e-3);
  for (std::size_t b = 0; b < 72; ++b) {
    // The bin mean of 10 sin over [lo, hi): 10 (cos lo - cos hi) / (hi - lo), plus 2; the
    // samples' mean differs from it by up to half a sample's step times the slope,
    // 10 omega dt / 2 = 3.1e-3.
    const double deg = std::numbers::pi / 180.0, lo = 5.0 * deg * static_cast<double>(b),
                 hi = lo + 5.0 * deg;
    const double want = 10.0 * (std::cos(lo) - std::cos(hi)) / (hi - lo) + 2.0;
    EXPECT_NEAR(c.mean[b], want, 3.2e-3) << "bin " << b;
    EXPECT_NEAR(c.angle_deg[b], 2.5 + 5.0 * static_cast<double>(b), 1e-12);
    EXPECT_LE(c.min[b], c.mean[b]);
    EXPECT_GE(c.max[b], c.mean[b]);
    EXPECT_LT(c.max[b], 12.0 + 1e-9);  // the start-up rows are left out
  }
}

TEST(ReportPage, TextIsEscapedAndScriptDataCannotCloseItsElement) {
  EXPECT_EQ(escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  Page page("x</script><script>alert(1)</script>");
  Chart c("</script>", "t", "y");
  c.x = {0.0, 1.0};
  c.series.push_back({"s", {1.0, std::nan("")}});
  page.section("s", page.chart(c));
  const std::string html = page.html();
  EXPECT_EQ(html.find("</script><script>alert"), std::string::npos);
  EXPECT_NE(html.find("<\\/script>"), std::string::npos);     // in the JSON
  EXPECT_NE(html.find("\"y\":[1,null]"), std::string::npos);  // NaN is a gap
}

}  // namespace
}  // namespace tilth::report
