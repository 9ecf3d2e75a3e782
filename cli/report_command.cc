// `touchdown report DIR [-o FILE]`: a self-contained HTML report (DIR/report.html) of any
// output directory: simulate, modes -o, sweep, optimize, identify (see docs/report.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common.h"
#include "report_data.h"
#include "report_html.h"

namespace touchdown::cli {
namespace {

struct ReportCliOptions {
  std::string dir;
  std::string output;        ///< default DIR/report.html
  size_t max_points = 4000;  ///< points per displayed time trace
};

int RunReport(const ReportCliOptions& o) {
  if (o.max_points < 16)
    throw sim::InputError("--max-points: expected at least 16, found " +
                          std::to_string(o.max_points));
  report::CollectOptions co;
  co.max_points = o.max_points;
  const nlohmann::json data = report::CollectReportData(o.dir, co);
  const std::string html = report::RenderReportHtml(data);
  const std::string path =
      o.output.empty() ? (std::filesystem::path(o.dir) / "report.html").string() : o.output;
  std::ofstream out(path, std::ios::binary);
  out.write(html.data(), static_cast<std::streamsize>(html.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
  std::printf("%s\n", path.c_str());
  return 0;
}

}  // namespace

void RegisterReport(CLI::App& app) {
  auto* o = new ReportCliOptions;  // lives as long as the process
  CLI::App* cmd = app.add_subcommand(
      "report", "self-contained HTML report (DIR/report.html) of an output directory");
  cmd->add_option("dir", o->dir,
                  "output directory of simulate, modes -o, sweep, optimize or identify")
      ->required();
  cmd->add_option("-o,--output", o->output, "HTML file to write (default DIR/report.html)");
  cmd->add_option("--max-points", o->max_points,
                  "about this many points per displayed time trace (min/max decimation)")
      ->capture_default_str();
  cmd->callback([o] { RunCommand([o] { return RunReport(*o); }); });
}

}  // namespace touchdown::cli
