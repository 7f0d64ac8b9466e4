#pragma once
// matio and HDF5 report problems by printing them; the readers keep matio's last error for their own messages
// and silence HDF5's error stack (printed for every corrupt v7.3 file).
#include <string>

namespace imutk::io::detail {

// Installs the quiet handlers once per process; call before any matio call.
void quiet_matio();

// " (matio's last error)", or "" when it reported none; clears it.
[[nodiscard]] std::string take_matio_detail();
void clear_matio_detail();

}  // namespace imutk::io::detail
