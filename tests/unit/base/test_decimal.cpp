#include <gtest/gtest.h>

#include "base/decimal.h"

namespace {

using base::parse_digit_pair;
using base::parse_digits;

TEST(Decimal, DigitsAndNothingElse) {
    EXPECT_EQ(parse_digits("0", 7), 0u);
    EXPECT_EQ(parse_digits("0042", 7), 42u);
    EXPECT_EQ(parse_digits("9999999", 7), 9999999u);
    EXPECT_EQ(parse_digits("10000000", 7), std::nullopt); // one digit too many
    EXPECT_EQ(parse_digits("", 7), std::nullopt);
    EXPECT_EQ(parse_digits("+1", 7), std::nullopt);
    EXPECT_EQ(parse_digits("-1", 7), std::nullopt);
    EXPECT_EQ(parse_digits(" 1", 7), std::nullopt);
    EXPECT_EQ(parse_digits("1 ", 7), std::nullopt);
    EXPECT_EQ(parse_digits("1e3", 7), std::nullopt);
    EXPECT_EQ(parse_digits("999999999", 9), 999999999u);
    EXPECT_EQ(parse_digits("1", 10), std::nullopt); // more than 9 digits could overflow
}

TEST(Decimal, PairsAroundOneSeparator) {
    EXPECT_EQ(parse_digit_pair("1280x720", 'x', 6), std::pair(1280u, 720u));
    EXPECT_EQ(parse_digit_pair("2/4", '/', 7), std::pair(2u, 4u));
    EXPECT_EQ(parse_digit_pair("2/4/8", '/', 7), std::nullopt);
    EXPECT_EQ(parse_digit_pair("x720", 'x', 6), std::nullopt);
    EXPECT_EQ(parse_digit_pair("1280x", 'x', 6), std::nullopt);
    EXPECT_EQ(parse_digit_pair("1280X720", 'x', 6), std::nullopt);
    EXPECT_EQ(parse_digit_pair("1234567x1", 'x', 6), std::nullopt);
}

} // namespace
