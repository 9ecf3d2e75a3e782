// Fuzz target: the measured-data CSV reader of `touchdown identify` (touchdown::identify),
// then what identify does with a file it accepted: a PCHIP interpolant per channel, evaluated
// (value and derivative) at every sample and between samples, and the window check.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "touchdown/core/error.h"
#include "touchdown/identify/measured_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace id = touchdown::identify;
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The channels of a vertical rotor with one ABB: the reader refuses others (did-you-mean).
  static const std::vector<std::string> known = {"ABB.z", "ABB.tilt", "ABB.force", "rotor.speed",
                                                 "BB1.x", "BB1.y",    "BB1.force"};
  for (const std::vector<std::string>* channels :
       {static_cast<const std::vector<std::string>*>(nullptr), &known}) {
    try {
      const id::MeasuredData d =
          id::ParseMeasuredData(text, "<fuzz>", channels ? *channels : std::vector<std::string>{});
      id::CheckCovers(d, d.time.front(), d.time.back(), "<fuzz window>");
      std::vector<double> times;
      for (size_t i = 0; i < d.time.size(); ++i) {
        times.push_back(d.time[i]);
        if (i + 1 < d.time.size()) {
          const double mid = d.time[i] + (d.time[i + 1] - d.time[i]) / 2;
          if (mid >= d.time[i] && mid <= d.time[i + 1]) times.push_back(mid);
        }
      }
      for (const std::string& c : d.channels) {
        const id::ChannelInterpolant f(d, c);
        (void)f.At(times);
        (void)f.Prime(d.time.front());
        (void)f.Prime(d.time.back());
      }
    } catch (const touchdown::InputError&) {
    }
  }
  return 0;
}
