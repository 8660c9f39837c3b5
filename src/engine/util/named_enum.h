// Enums whose values have names (stored in genomes and stores, printed, parsed from configs and
// genome text): one list per enum, in the spirit of MuJoCo's X-macro field lists. An enum is
// written once, as a list macro of (enumerator, "name", ...) entries:
//
//   #define FORAGE_OUTCOMES(X) X(kCompleted, "completed") X(kDiverged, "diverged")
//   FORAGE_NAMED_ENUM(Outcome, uint8_t, FORAGE_OUTCOMES)
//
// which declares the enum, its values 0, 1, 2, ... in the list's order (never reorder a stored
// enum; add at the end), and its names. Name(), the parser, the count and the "expected ..."
// text of a message all come from that one list, so a value cannot lack a name, a parser
// cannot miss a value and a count cannot go stale. Entries may carry more columns after the
// name (NeuronType's inputs and parameters), which other tables expand from the same list.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace forage {

template <typename E>
struct NamedValue {
  E value;
  std::string_view name;
};

#define FORAGE_NAMED_ENUMERATOR(id, ...) id,
#define FORAGE_NAMED_ENTRY(id, text, ...) {Self::id, text},

// Declares `enum class Type : Base` with LIST's enumerators and `NamesOf(Type)`, the list of
// its values and names (found by argument-dependent lookup, so the helpers below work for any
// named enum of namespace forage).
#define FORAGE_NAMED_ENUM(Type, Base, LIST)                                   \
  enum class Type : Base { LIST(FORAGE_NAMED_ENUMERATOR) };                   \
  namespace named_enum_values {                                               \
  struct Type##Names {                                                        \
    using Self = Type;                                                        \
    static constexpr NamedValue<Type> kValues[] = {LIST(FORAGE_NAMED_ENTRY)}; \
  };                                                                          \
  }                                                                           \
  constexpr std::span<const NamedValue<Type>> NamesOf(Type) {                 \
    return named_enum_values::Type##Names::kValues;                           \
  }

// How many values the enum has.
template <typename E>
constexpr size_t EnumCount() {
  return NamesOf(E{}).size();
}

// Whether `raw` (as read from a file or a store) is one of the enum's values.
template <typename E>
constexpr bool IsEnumValue(size_t raw) {
  return raw < EnumCount<E>();
}

template <typename E>
constexpr std::string_view EnumName(E value) {
  const size_t i = static_cast<size_t>(value);
  return i < EnumCount<E>() ? NamesOf(E{})[i].name : std::string_view("?");
}

template <typename E>
constexpr std::optional<E> EnumFromName(std::string_view name) {
  for (const NamedValue<E>& v : NamesOf(E{})) {
    if (v.name == name) return v.value;
  }
  return std::nullopt;
}

// Every value, in order.
template <typename E>
std::vector<E> EnumValues() {
  std::vector<E> values;
  for (const NamedValue<E>& v : NamesOf(E{})) values.push_back(v.value);
  return values;
}

// Every name, in order.
template <typename E>
std::vector<std::string> EnumNames() {
  std::vector<std::string> names;
  for (const NamedValue<E>& v : NamesOf(E{})) names.emplace_back(v.name);
  return names;
}

// "a, b or c": what a message says was expected.
template <typename E>
std::string EnumAlternatives() {
  std::string text;
  const auto values = NamesOf(E{});
  for (size_t i = 0; i < values.size(); ++i) {
    text += i == 0 ? "" : i + 1 == values.size() ? " or " : ", ";
    text += values[i].name;
  }
  return text;
}

}  // namespace forage
