#pragma once
// A check of a MAT file's structure before it is handed to matio, which trusts the sizes a header states: a
// 186-byte "v4" file claiming a 10^8-element matrix costs it seconds and gigabytes before it reports anything.
#include <filesystem>
#include <string>

namespace imutk::io::detail {

// Throws InputError naming `source` unless the file is a plausible MAT file (IoError when it cannot be read):
//  - v5 (version 0x0100) or v7.3 (0x0200, an HDF5 file with the 512-byte MAT header as its user block): the
//    128-byte header with the "IM"/"MI" endian indicator, and for v7.3 the HDF5 signature at byte 512;
//  - v4 (no file header): a sequence of matrices whose 20-byte headers (type MOPT, rows, columns, imaginary flag,
//    name length) are valid and whose names and data all fit in the file, ending exactly at its end.
// Contents that passed (below 64 MiB) are not checked again in this process.
void check_mat_header(const std::filesystem::path& path, const std::string& source);
// The check itself, every time.
void check_mat_structure(const std::filesystem::path& path, const std::string& source);

}  // namespace imutk::io::detail
