#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include <mint/experiment/plots.hpp>
#include <mint/experiment/progress.hpp>

using namespace mint::experiment;

TEST(ProgressBar, RendersFractionAndClamps) {
  EXPECT_EQ(render_progress_line(150, 600, 8, "s", ""), "[##......]  25.0%  150.0/600.0 s");
  EXPECT_EQ(render_progress_line(900, 600, 4, "s", "overruns 0"), "[####] 100.0%  900.0/600.0 s  overruns 0");
  EXPECT_EQ(render_progress_line(-5, 600, 4, "s", ""), "[....]   0.0%  -5.0/600.0 s");
  EXPECT_EQ(render_progress_line(1, 0, 2, "s", ""), "[..]   0.0%  1.0/0.0 s");
}

TEST(ProgressBar, RedrawsInPlaceAndFinishesWithANewline) {
  std::ostringstream out;
  {
    ProgressBar bar(out, 10.0, "s", true, std::chrono::milliseconds(0));
    bar.update(5.0, "long detail text");
    bar.update(6.0);
    bar.finish();
    bar.finish();  // once only
  }
  const std::string s = out.str();
  EXPECT_EQ(s.front(), '\r');
  EXPECT_NE(s.find(" 50.0%  5.0/10.0 s  long detail text"), std::string::npos);
  EXPECT_NE(s.find(" 60.0%"), std::string::npos);
  EXPECT_EQ(s.back(), '\n');
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);
  EXPECT_NE(s.find("100.0%"), std::string::npos);
  // The shorter second line blanks the rest of the first.
  const auto second = s.find("\r", 1);
  EXPECT_NE(s.find("     ", second), std::string::npos);
}

TEST(ProgressBar, DisabledWritesNothingAndRateLimits) {
  std::ostringstream off;
  {
    ProgressBar bar(off, 10.0, "s", false);
    bar.update(3.0);
    bar.finish();
  }
  EXPECT_TRUE(off.str().empty());
  std::ostringstream limited;
  ProgressBar bar(limited, 10.0, "s", true, std::chrono::hours(1));
  bar.update(1.0);
  bar.update(2.0);  // too soon: not drawn
  EXPECT_EQ(limited.str().find("20.0%"), std::string::npos);
  EXPECT_NE(limited.str().find("10.0%"), std::string::npos);
}

TEST(Gnuplot, QuotingAndProgramLookup) {
  EXPECT_EQ(gnuplot_quote("a'b c"), "'a''b c'");
  EXPECT_FALSE(program_available("/nonexistent/gnuplot"));
  EXPECT_FALSE(program_available("mint-no-such-program-xyz"));
  EXPECT_TRUE(program_available("sh"));
  EXPECT_EQ(run_gnuplot("/nonexistent/gnuplot", "x=1", "s.gp", "/dev/null"), -1);
  EXPECT_FALSE(embedded_script("fig9.gp").empty());
  EXPECT_TRUE(embedded_script("nope.gp").empty());
}
