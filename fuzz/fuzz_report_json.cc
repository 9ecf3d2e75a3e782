// Fuzz target: the JSON reader of `touchdown report` (summary.json, model.json, modes.json, ...):
// malformed or deeply nested text must be an InputError, never a crash or a stack overflow;
// what parses is also rendered as the page's data script (JsonForScript).
#include <cstddef>
#include <cstdint>
#include <string>

#include "report_data.h"
#include "report_html.h"
#include "touchdown/core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::ordered_json j = touchdown::cli::report::ParseJsonText(text, "<fuzz>");
    (void)touchdown::cli::report::JsonForScript(j);
  } catch (const touchdown::InputError&) {
  }
  return 0;
}
