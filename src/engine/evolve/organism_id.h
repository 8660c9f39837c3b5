// An organism's number, one type from the store to the command line: an id is never read as
// signed in one place and unsigned in another. Ids count from 1 in a store; 0 is "none" (a
// founder's parent, a random initial population). SQLite keeps integers as signed 64-bit, and
// every id fits: ids are at most 2^63 - 1.
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/util/status.h"

namespace forage {

class OrganismId {
 public:
  constexpr OrganismId() = default;
  constexpr explicit OrganismId(uint64_t value) : value_(value) {}

  // An id column's value as SQLite returns it; stored() gives back the same value, whatever
  // it is (forage writes only positive ids).
  static constexpr OrganismId Stored(int64_t stored) {
    return OrganismId(static_cast<uint64_t>(stored));
  }
  // Text such as "7513": a whole number in [1, 2^63 - 1]; `what` names the text in messages
  // ("--organism: 'x' is not an id (a positive integer)").
  static Result<OrganismId> Parse(std::string_view text, std::string_view what);
  // The id `text` names, when it is one; otherwise it names something else (a genome file,
  // for a command that takes either).
  static std::optional<OrganismId> IfId(std::string_view text);

  constexpr uint64_t value() const { return value_; }
  // As SQLite binds it.
  constexpr int64_t stored() const { return static_cast<int64_t>(value_); }
  constexpr bool none() const { return value_ == 0; }
  std::string text() const { return std::to_string(value_); }

  friend constexpr auto operator<=>(OrganismId, OrganismId) = default;

 private:
  uint64_t value_ = 0;
};

}  // namespace forage
