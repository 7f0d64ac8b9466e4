#include "imutk/core/vocabulary.hpp"

namespace imutk {

std::string display_name(const GroupId& group) {
  return group.motor == "enabled" ? group.position : group.position + " (motor " + group.motor + ")";
}

std::string qualified_name(const GroupId& group) {
  return group.motor.empty() ? group.position : group.position + " (motor " + group.motor + ")";
}

std::string compact_name(const GroupId& group) {
  return group.position + (group.motor == "disabled" ? " (motor off)" : "");
}

}  // namespace imutk
