#pragma once
// Allan curves as text: the CSV and the fixed-width table that allan-variance prints. The JSON form belongs to the
// noise-fit file (noise/fit_file.hpp), which carries the fits beside the curves.
#include <string>
#include <vector>

#include "imutk/allan/deviation.hpp"

namespace imutk::allan {

// One row per point, header "channel,units,deviation,data_type,tau,m,n,dev,lo,hi,alpha,edf"; numbers in their
// shortest round-trip form. Channel and unit names are quoted per RFC 4180, with a leading apostrophe where a
// spreadsheet would read them as a formula.
[[nodiscard]] std::string format_csv(const std::vector<AllanCurve>& curves);

// One block per curve: a title line "<channel> [units]  OADEV  (rate data)" after a blank line, a column header and
// one line per point.
[[nodiscard]] std::string format_table(const std::vector<AllanCurve>& curves);

}  // namespace imutk::allan
