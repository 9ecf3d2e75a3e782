#pragma once
/// `touchdown report`: the self-contained HTML page. One file that opens offline: plotly.js
/// (embedded at build time, report_assets.h, about 4.6 MB), the data of CollectReportData as
/// JSON in a <script type="application/json" id="td-data"> element, and the page script that
/// draws it. The page reports its own state for tests and for people:
///   - <div id="td-errors">: one <div class="td-error"> per script error or failed plot
///     (window.onerror, unhandled promise rejections, exceptions while plotting);
///   - <div id="td-status" data-state="done" data-plots="N" data-rendered="M">: set when
///     every plot was attempted; M counts plot containers that hold a plotly SVG.
#include <nlohmann/json.hpp>
#include <string>

namespace touchdown::cli::report {

/// The whole page for `data` (see CollectReportData).
std::string RenderReportHtml(const nlohmann::ordered_json& data);

/// `j` as text that is safe inside a <script> element: compact JSON with every '<' written as
/// \u003c (so neither "</script" nor "<!--" can appear) and invalid UTF-8 replaced.
std::string JsonForScript(const nlohmann::ordered_json& j);

/// `s` with & < > " ' escaped for HTML text and attribute values.
std::string HtmlEscape(const std::string& s);

}  // namespace touchdown::cli::report
