// A choice among named values, spelt once: a table of {spelling, value} from which a parser, the
// list of allowed spellings (a config schema's, a --help text's) and the way back from a value to
// its spelling all come, so that no spelling is written twice. Header-only: the tables are
// constexpr arrays of their users' enums.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::io {

template <class Enum>
struct Choice {
  const char* name;  // the spelling (YAML value, --option argument)
  Enum value;
};

// The value spelt `name`; none if the table has no such spelling.
template <class Enum, std::size_t N>
std::optional<Enum> find_choice(const std::array<Choice<Enum>, N>& choices, std::string_view name) {
  for (const auto& choice : choices)
    if (name == choice.name) return choice.value;
  return std::nullopt;
}

// The value spelt `text`; otherwise throws dancepro::Error("LABEL: expected a, b or c, got 'text'"),
// LABEL naming where the text came from (a config key, a --option).
template <class Enum, std::size_t N>
Enum parse_choice(const std::array<Choice<Enum>, N>& choices, const std::string& text, const std::string& label);

// The spelling of `value` ("?" for a value the table lacks).
template <class Enum, std::size_t N>
const char* choice_name(const std::array<Choice<Enum>, N>& choices, Enum value) {
  for (const auto& choice : choices)
    if (choice.value == value) return choice.name;
  return "?";
}

// Every spelling, in the table's order.
template <class Enum, std::size_t N>
std::vector<std::string> choice_names(const std::array<Choice<Enum>, N>& choices) {
  std::vector<std::string> names;
  for (const auto& choice : choices) names.emplace_back(choice.name);
  return names;
}

// The spellings joined, `last_separator` before the last: "a, b or c" from (", ", " or "),
// "a|b|c" from ("|", "|").
template <class Enum, std::size_t N>
std::string join_choices(const std::array<Choice<Enum>, N>& choices, std::string_view separator,
                         std::string_view last_separator) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? last_separator : separator;
    out += choices[i].name;
  }
  return out;
}

template <class Enum, std::size_t N>
Enum parse_choice(const std::array<Choice<Enum>, N>& choices, const std::string& text, const std::string& label) {
  if (const std::optional<Enum> value = find_choice(choices, text)) return *value;
  throw Error(label + ": expected " + join_choices(choices, ", ", " or ") + ", got '" + text + "'");
}

}  // namespace dancepro::io
