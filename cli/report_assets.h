#pragma once
/// plotly.js and the page code of report/, embedded at build time (report/embed.js turns the npm
/// package plotly.js-dist-min, pinned in report/package-lock.json, into a generated .cc), so that
/// `touchdown report` writes self-contained HTML with no file needed at run time.
#include <cstddef>
#include <string>
#include <string_view>

namespace touchdown::cli::report {

/// Version of the embedded plotly.js-dist-min package, e.g. "2.35.3".
std::string_view PlotlyVersion();
/// Size of the embedded plotly.min.js, bytes (about 4.6 MB).
size_t PlotlyJsSize();
/// Appends the whole plotly.min.js (with "</script" written "<\/script") to *out.
void AppendPlotlyJs(std::string* out);

/// The page's own code, report/report.css, report/error_capture.js (runs before plotly.js and
/// collects every script error into #td-errors) and report/app.js (reads #td-data and draws
/// every section), embedded at build time by cmake/embed_text.cmake.
std::string_view ReportCss();
std::string_view ReportErrorCaptureJs();
std::string_view ReportAppJs();

}  // namespace touchdown::cli::report
