// The Kalman tuning a noise-fit file leads to (kalman::tune) and the firmware header written from it: every
// channel is tuned and put in a header, which must hold no line of the file's text outside a // comment.
#include <cstdlib>
#include <sstream>

#include "fuzz_support.hpp"
#include "imutk/kalman/tuning.hpp"
#include "imutk/kalman/tuning_io.hpp"
#include "imutk/noise/fit_file.hpp"

namespace {

// Every line of a generated header is a comment, blank, or one of the generator's own directives and macro
// lines; anything else would be user text turned into code.
bool header_is_safe(const std::string& header) {
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line.starts_with("//") || line.starts_with("#ifndef KALMAN_TUNING_H") ||
        line.starts_with("#define KALMAN_") || line.starts_with("#endif  // KALMAN_TUNING_H") ||
        line.starts_with("  do {") || line.starts_with("    (filter).set") || line.starts_with("  } while (0)"))
      continue;
    return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  imutk::fuzz::refuse_or_accept([&] {
    for (const auto& model : imutk::noise::read_fit_file(imutk::fuzz::text(data, size), "fuzz.json").models()) {
      imutk::fuzz::refuse_or_accept([&] {
        imutk::kalman::AngleMeasurement measurement;
        measurement.angle_std_deg = 0.1;
        measurement.angle_std_source = "fuzz";
        const auto tuning = imutk::kalman::tune(model, measurement);
        const std::string header = imutk::kalman::firmware_header(
            {{"KALMAN_" + std::to_string(size % 7), "channel " + model.channel + " [" + model.units + "]", tuning}},
            {"fuzz.json channel " + model.channel, "2026-01-01", "KALMAN"});
        if (!header_is_safe(header)) std::abort();
      });
    }
  });
  return 0;
}
