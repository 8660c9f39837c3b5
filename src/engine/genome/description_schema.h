// The engine's side of a description: which parts and fields exist, what values each field
// can physically take, and the checks that tie fields together. The parser fills the values.
#pragma once

#include <array>
#include <string_view>

#include "engine/genome/description.h"

namespace forage {

// A Description with every part and field named and bounded, and nothing declared.
Description EmptyDescription();

PartSpec* FindPart(Description& description, std::string_view name);
std::array<const PartSpec*, 6> AllParts(const Description& description);

// Whether the part's elements vary in number (all but effector).
bool HasCount(const PartSpec& part);
// The smallest count the engine accepts for one container of the part.
int64_t MinCount(const PartSpec& part);
// The engine's hard limit for one container of the part (limits.h).
int64_t HardLimit(const PartSpec& part);

// A declared field's range, initial value and bounds agree.
Status CheckFieldRange(const FieldSpec& field);
// A part's count and limit agree.
Status CheckPartConsistency(const PartSpec& part);
// Rules across fields (joint minimum below maximum); the message starts with a line number.
Status CheckCrossFieldRules(const Description& description);

}  // namespace forage
