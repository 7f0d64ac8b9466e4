#include "imutk/core/vocabulary.hpp"

namespace imutk {

std::string qualified_name(const GroupId& group) {
  std::string conditions;
  for (const GroupCondition& c : group.conditions)
    conditions += (conditions.empty() ? "" : ", ") + c.factor + " " + c.level;
  return conditions.empty() ? group.position : group.position + " (" + conditions + ")";
}

}  // namespace imutk
