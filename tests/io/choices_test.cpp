// io/choices.hpp: one table of spellings gives the parser, the way back and the lists.
#include "dancepro/io/choices.hpp"

#include <gtest/gtest.h>

namespace {

using dancepro::io::Choice;

enum class Shade { Light, Dark, Grey };
constexpr std::array<Choice<Shade>, 3> kShades = {{{"light", Shade::Light}, {"dark", Shade::Dark}, {"grey", Shade::Grey}}};

TEST(Choices, FindsTheValueOfASpellingAndNoneForOthers) {
  EXPECT_EQ(dancepro::io::find_choice(kShades, "dark"), Shade::Dark);
  EXPECT_EQ(dancepro::io::find_choice(kShades, "Dark"), std::nullopt);  // spellings are exact
  EXPECT_EQ(dancepro::io::find_choice(kShades, ""), std::nullopt);
}

TEST(Choices, ParsesASpellingOrSaysWhereItCameFromAndWhatItAllows) {
  EXPECT_EQ(dancepro::io::parse_choice(kShades, "grey", "paint.shade"), Shade::Grey);
  try {
    dancepro::io::parse_choice(kShades, "Grey", "paint.shade");
    ADD_FAILURE() << "a spelling with a capital was accepted";
  } catch (const dancepro::Error& e) {
    EXPECT_STREQ(e.what(), "paint.shade: expected light, dark or grey, got 'Grey'");
  }
}

TEST(Choices, GivesEachValueItsSpelling) {
  for (const auto& choice : kShades) EXPECT_STREQ(dancepro::io::choice_name(kShades, choice.value), choice.name);
  EXPECT_STREQ(dancepro::io::choice_name(kShades, static_cast<Shade>(7)), "?");
}

TEST(Choices, ListsAndJoinsTheSpellingsInTheTablesOrder) {
  EXPECT_EQ(dancepro::io::choice_names(kShades), (std::vector<std::string>{"light", "dark", "grey"}));
  EXPECT_EQ(dancepro::io::join_choices(kShades, ", ", " or "), "light, dark or grey");
  EXPECT_EQ(dancepro::io::join_choices(kShades, "|", "|"), "light|dark|grey");
  constexpr std::array<Choice<Shade>, 1> one = {{{"light", Shade::Light}}};
  EXPECT_EQ(dancepro::io::join_choices(one, ", ", " or "), "light");
}

}  // namespace
