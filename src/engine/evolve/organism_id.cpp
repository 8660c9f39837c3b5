#include "engine/evolve/organism_id.h"

#include "engine/util/number_format.h"

namespace forage {

std::optional<OrganismId> OrganismId::IfId(std::string_view text) {
  const std::optional<int64_t> value = ParseInt64(text);
  if (!value || *value < 1) return std::nullopt;
  return OrganismId(static_cast<uint64_t>(*value));
}

Result<OrganismId> OrganismId::Parse(std::string_view text, std::string_view what) {
  const std::optional<int64_t> value = ParseInt64(text);
  if (!value || *value < 1) {
    return Status::InvalidInput(std::string(what) + ": '" + std::string(text) +
                                "' is not an id (a positive integer)");
  }
  return OrganismId(static_cast<uint64_t>(*value));
}

}  // namespace forage
