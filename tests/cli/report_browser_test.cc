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

#include "util/test_util.h"

namespace {

namespace fs = std::filesystem;

using Result = touchdown::testing::ShellResult;
Result Shell(const std::string& cmd) { return touchdown::testing::RunShell(cmd); }

std::string Bin() { return TOUCHDOWN_BIN; }

std::string FindChromium() {
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (access(c, X_OK) == 0) return c;
  const Result r = Shell("command -v chromium 2>/dev/null");
  return r.status == 0 && !r.out.empty() ? r.out.substr(0, r.out.find('\n')) : "";
}

std::string FreshDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("td_browser_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// The DOM of `html` after its scripts ran (stdout of chromium --dump-dom; stderr discarded:
// it has the usual D-Bus noise of a headless machine).
std::string DumpDom(const std::string& chromium, const std::string& html) {
  const std::string profile = FreshDir("profile_" + std::to_string(getpid()) + "_" +
                                       fs::path(html).parent_path().filename().string());
  const std::string cmd =
      "HOME=" + profile + " timeout 90 " + chromium +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --user-data-dir=" +
      profile + " --virtual-time-budget=10000 --dump-dom file://" + fs::absolute(html).string() +
      " 2>/dev/null";
  const Result r = Shell(cmd);
  fs::remove_all(profile);
  EXPECT_EQ(r.status, 0) << "chromium failed: " << cmd;
  return r.out;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size()))
    ++n;
  return n;
}

// Checks the page's own report (#td-status) and the DOM; returns the number of plots.
int ExpectRendered(const std::string& dom, int min_plots) {
  std::smatch m;
  const std::regex status(
      "id=\"td-status\" data-state=\"done\" data-plots=\"(\\d+)\" data-rendered=\"(\\d+)\"");
  if (!std::regex_search(dom, m, status)) {
    ADD_FAILURE() << "the page did not mark itself done (#td-status); DOM size " << dom.size();
    return 0;
  }
  const int plots = std::stoi(m[1]), rendered = std::stoi(m[2]);
  EXPECT_GE(plots, min_plots);
  EXPECT_EQ(rendered, plots) << "plot containers without a plotly SVG";
  EXPECT_GE(Count(dom, "class=\"main-svg\""), static_cast<size_t>(plots));
  EXPECT_EQ(Count(dom, "class=\"td-error\""), 0u)
      << "script errors: " << dom.substr(dom.find("id=\"td-errors\""), 2000);
  return plots;
}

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
  const std::string dir = FreshDir("sim");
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

TEST_F(ReportBrowser, StudyReportsRender) {
  // sweep + optimization outputs in one directory, identification in another (synthetic).
  const std::string a = FreshDir("study"), b = FreshDir("ident");
  std::ofstream(a + "/sweep.csv") << "scenario,axial_backup_bearings.ABB.radius,vval_max\n"
                                     "s5,0.05,120\ns5,0.1,100\ns5,0.15,90\n"
                                     "s15,0.05,220\ns15,0.1,160\ns15,0.15,140\n";
  std::ofstream(a + "/history.csv")
      << "evaluation,axial_backup_bearings.ABB.radius,objective,status\n"
         "1,0.1,130,ok\n2,0.12,,failed\n3,0.15,110,ok\n4,0.14,105,ok\n";
  std::ofstream(a + "/result.json") << R"({"best": {"axial_backup_bearings.ABB.radius": 0.14},
      "objective": 105, "nlopt_result": "XTOL_REACHED", "evaluations": 4, "failed_evaluations": 1})";
  std::ofstream(b + "/result.json") << R"({"parameters": {
      "axial_backup_bearings.ABB.stiffness": {"value": 2e8, "std_error": 3e6, "initial": 1e8},
      "axial_backup_bearings.ABB.friction": {"value": 0.12, "std_error": 0.01, "initial": 0.2}},
      "correlation": [[1, -0.2], [-0.2, 1]], "cost": 3.5, "termination": "CONVERGENCE"})";
  {
    std::ofstream f(b + "/fit.csv");
    f << "time,ABB.force.measured,ABB.force.fitted\n";
    for (int i = 0; i < 500; ++i)
      f << i * 1e-3 << "," << 100 * (i % 50) + 3 << "," << 100 * (i % 50) << "\n";
  }
  for (const std::string& d : {a, b}) {
    const Result r = Shell(Bin() + " report " + d + " 2>&1");
    ASSERT_EQ(r.status, 0) << r.out;
  }
  const std::string da = DumpDom(chromium_, a + "/report.html");
  ExpectRendered(da, 3);  // sweep curve, convergence, variable per evaluation
  EXPECT_THAT(da, ::testing::HasSubstr(">vval_max</text>"));
  EXPECT_THAT(da, ::testing::HasSubstr(">Convergence: objective</text>"));
  const std::string db = DumpDom(chromium_, b + "/report.html");
  ExpectRendered(db, 2);  // correlation heatmap, measured vs fitted
  EXPECT_THAT(db, ::testing::HasSubstr(">Parameter correlation</text>"));
}

TEST_F(ReportBrowser, ScriptErrorsAreCaughtAndMarked) {
  // The check above is only worth something if an error would show: break a copy of a page.
  const std::string dir = FreshDir("broken");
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
