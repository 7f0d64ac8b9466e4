#include "imutk/core/vocabulary.hpp"

namespace imutk {

std::string qualified_name(const GroupId& group) {
  return group.motor.empty() ? group.position : group.position + " (motor " + group.motor + ")";
}

}  // namespace imutk
