// `touchdown report` in a real browser: headless Chromium (Debian's chromium package, installed
// by `make test`) opens the HTML from file:// with no network and no server, and the test reads
// the DOM after the scripts ran: every plot container holds a plotly SVG (class "main-svg"),
// the page marked itself done, and no script error was recorded (<div class="td-error">).
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "report_browser_util.h"
#include "util/test_util.h"

namespace {

namespace fs = std::filesystem;

using touchdown::testing::report::Count;
using touchdown::testing::report::DumpDom;
using touchdown::testing::report::ExpectRendered;
using touchdown::testing::report::FindChromium;
using touchdown::testing::report::FreshDir;
using touchdown::testing::report::Result;
using touchdown::testing::report::Shell;

std::string Bin() { return TOUCHDOWN_BIN; }

class ReportBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = FindChromium();
    if (chromium_.empty())
      GTEST_SKIP() << "chromium is not installed (Debian package `chromium`; `make test` installs "
                      "it): the browser test of the HTML report cannot run";
  }
  std::string chromium_;
};

TEST_F(ReportBrowser, SimulationAndModesReportRendersEveryPlot) {
  const std::string dir = FreshDir("sim_" + std::to_string(getpid()));
  const std::string problem = touchdown::testing::SourcePath("problems/turbo_2400kg.yaml");
  // A short drop with every channel kind: 4 ABB pads, a rolling BB2 with an inner race.
  const std::string bb2 =
      "\"backup_bearings.BB2={type: rolling, at: 3.40, clearance: 0.25e-3, journal_radius: 0.09, "
      "contact: {law: linear, stiffness: 5e8, damping: 5e3}, friction: 0.15, "
      "inner_race: {inertia: 0.02, drag_torque: 0.1}}\"";
  const std::string sets =
      " --set simulation.duration=0.08 --set axial_backup_bearings.ABB.pads=4 --set " + bb2;
  Result r = Shell(Bin() + " simulate " + problem + " -o " + dir + sets + " --quiet 2>&1");
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_TRUE(fs::exists(dir + "/model.json"));
  r = Shell(Bin() + " modes " + problem + " -o " + dir + sets +  // the same problem: no warning
            " --speed-rpm 0 6000 --campbell-points 6 --grid 11 2>&1");
  ASSERT_EQ(r.status, 0) << r.out;
  r = Shell(Bin() + " report " + dir + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, dir + "/report.html\n") << "report prints only the path";

  const std::string dom = DumpDom(chromium_, dir + "/report.html");
  // sketch, 2 x 6 orbit windows, BB displacement, contact forces, pad forces, AMB displacement,
  // axial/tilt, speeds, the first four again against speed, Vval, Campbell.
  ExpectRendered(dom, 25);
  // Rendered SVG text (legend entries, titles), not the page's data or script source.
  for (const char* text : {">ABB.pad4.force</text>", ">BB2.inner_race_speed</text>",
                           ">Campbell diagram (damped frequencies)</text>", ">BB1, t = 0.05",
                           ">Contact forces against speed</text>", ">Rotor layout: "})
    EXPECT_THAT(dom, ::testing::HasSubstr(text));
}

// The study and identification pages are tested on real outputs in report_study_test.cc.

TEST_F(ReportBrowser, ScriptErrorsAreCaughtAndMarked) {
  // The check above is only worth something if an error would show: break a copy of a page.
  const std::string dir = FreshDir("broken_" + std::to_string(getpid()));
  std::ofstream(dir + "/sweep.csv") << "axial_backup_bearings.ABB.radius,vval_max\n0.1,1\n0.2,2\n";
  ASSERT_EQ(Shell(Bin() + " report " + dir + " 2>&1").status, 0);
  std::string html;
  {
    std::ifstream in(dir + "/report.html", std::ios::binary);
    html.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const size_t end = html.rfind("</body>");
  ASSERT_NE(end, std::string::npos);
  html.insert(end, "<script>tdNoSuchFunction();</script>");
  std::ofstream(dir + "/broken.html", std::ios::binary) << html;
  const std::string dom = DumpDom(chromium_, dir + "/broken.html");
  EXPECT_THAT(dom, ::testing::HasSubstr("class=\"td-error\""));
  EXPECT_THAT(dom, ::testing::HasSubstr("tdNoSuchFunction is not defined"));
}

}  // namespace
