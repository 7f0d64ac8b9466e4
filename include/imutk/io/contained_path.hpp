#pragma once
// Whether a file that another file names (a placement manifest's recording, a rosbag2 metadata.yaml's
// relative_file_paths) lies inside the naming file's folder. A manifest from elsewhere must not make a command
// read "../../../../etc/shadow"; the user can allow it (--allow-outside-paths).
#include <filesystem>

namespace imutk::io {

// True when `file`, with `..` and symbolic links resolved (as far as it exists), lies inside `folder` (resolved
// the same way).
[[nodiscard]] bool lies_inside(const std::filesystem::path& file, const std::filesystem::path& folder);

}  // namespace imutk::io
