#include "imutk/io/contained_path.hpp"

#include <algorithm>

namespace imutk::io {

bool lies_inside(const std::filesystem::path& file, const std::filesystem::path& folder) {
  std::error_code error;
  const auto inner = std::filesystem::weakly_canonical(std::filesystem::absolute(file, error), error);
  if (error) return false;
  const auto outer = std::filesystem::weakly_canonical(std::filesystem::absolute(folder, error), error);
  if (error) return false;
  // Component by component, so that /data/bag2 is not inside /data/bag.
  auto at = inner.begin();
  for (const auto& part : outer) {
    if (part.empty()) continue;  // a trailing separator
    if (at == inner.end() || *at != part) return false;
    ++at;
  }
  return at != inner.end();
}

}  // namespace imutk::io
