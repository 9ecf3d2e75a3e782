#include "report_html.h"

#include "report_assets.h"

namespace touchdown::cli::report {

std::string HtmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string JsonForScript(const nlohmann::ordered_json& j) {
  const std::string text = j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + 64);
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string RenderReportHtml(const nlohmann::ordered_json& data) {
  nlohmann::ordered_json d = data;
  d["plotly_version"] = std::string(PlotlyVersion());
  const std::string name = d.contains("model") && d["model"].contains("name")
                               ? d["model"]["name"].get<std::string>()
                               : d.value("dir_name", std::string("output"));
  std::string html;
  html.reserve(PlotlyJsSize() + (size_t{1} << 20));
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"touchdown report\">\n";
  html += "<title>touchdown report \xE2\x80\x94 " + HtmlEscape(name) + "</title>\n";
  html += "<style>";
  html += ReportCss();
  html += "</style>\n<script>";
  html += ReportErrorCaptureJs();
  html += "</script>\n<script>\n";
  AppendPlotlyJs(&html);
  html += "\n</script>\n<script type=\"application/json\" id=\"td-data\">";
  html += JsonForScript(d);
  html += "</script>\n</head>\n<body>\n<div id=\"td-errors\" hidden></div>\n";
  html += "<header><h1 id=\"td-title\">touchdown report</h1><div id=\"td-meta\"></div></header>\n";
  html += "<nav id=\"td-nav\"></nav>\n<main id=\"td-main\"></main>\n";
  html +=
      "<footer><div id=\"td-status\" data-state=\"loading\">rendering\xE2\x80\xA6</div>"
      "<div>Self-contained: plotly.js, the data and this page's script are inlined; it opens "
      "offline. Written by touchdown report.</div></footer>\n<script>";
  html += ReportAppJs();
  html += "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace touchdown::cli::report
