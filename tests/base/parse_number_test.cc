// Numbers from text (base/parse_number.h): the whole text or nothing, decimal unless
// hex is asked for, one sign rule, ranges checked, non-finite values only on request.
#include "base/parse_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pitchlab {
namespace {

constexpr std::int64_t kInt64Min = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();
constexpr std::uint64_t kUint64Max = std::numeric_limits<std::uint64_t>::max();

// Texts no parser takes: nothing, space around or inside, trailing junk.
constexpr std::string_view kNeverNumbers[] = {
    "",  " ",   " 5",  "5 ",  "\t5", "5\n", "5x",  "1.5x", "1 2", "x",     "+",
    "-", "++5", "+-5", "--5", "-+5", "+ 5", "- 5", "5-",   "1,5", "1_000", "0x"};

TEST(ParseNumberTest, NothingButANumberIsANumber) {
  for (std::string_view text : kNeverNumbers) {
    EXPECT_EQ(ParseInt64(text), std::nullopt) << "'" << text << "'";
    EXPECT_EQ(ParseUint64(text), std::nullopt) << "'" << text << "'";
    EXPECT_EQ(ParseDouble(text), std::nullopt) << "'" << text << "'";
    EXPECT_EQ(ParseDouble(text, NonFinite::kAccept), std::nullopt) << "'" << text << "'";
  }
}

TEST(ParseNumberTest, Int64TakesOneOptionalSign) {
  EXPECT_EQ(ParseInt64("0"), 0);
  EXPECT_EQ(ParseInt64("42"), 42);
  EXPECT_EQ(ParseInt64("+42"), 42);
  EXPECT_EQ(ParseInt64("-42"), -42);
  EXPECT_EQ(ParseInt64("-0"), 0);
  EXPECT_EQ(ParseInt64("+0"), 0);
}

TEST(ParseNumberTest, LeadingZerosAreDecimalNeverOctal) {
  EXPECT_EQ(ParseInt64("010"), 10);
  EXPECT_EQ(ParseInt64("-010"), -10);
  EXPECT_EQ(ParseUint64("010"), 10u);
  EXPECT_EQ(ParseUint64("0000000000000000000000000001"), 1u);
  EXPECT_EQ(ParseDouble("010"), 10.0);
  EXPECT_EQ(ParseDouble("007.50"), 7.5);
}

TEST(ParseNumberTest, IntegersAreNotHexNorFloats) {
  for (std::string_view text : {"0x10", "0X10", "1f", "1e3", "1.0", "1.", ".5", "inf"}) {
    EXPECT_EQ(ParseInt64(text), std::nullopt) << text;
    EXPECT_EQ(ParseUint64(text), std::nullopt) << text;
  }
}

TEST(ParseNumberTest, Int64RangeIsExact) {
  EXPECT_EQ(ParseInt64("9223372036854775807"), kInt64Max);
  EXPECT_EQ(ParseInt64("+9223372036854775807"), kInt64Max);
  EXPECT_EQ(ParseInt64("-9223372036854775808"), kInt64Min);
  EXPECT_EQ(ParseInt64("9223372036854775808"), std::nullopt);
  EXPECT_EQ(ParseInt64("-9223372036854775809"), std::nullopt);
  EXPECT_EQ(ParseInt64("99999999999999999999999"), std::nullopt);
}

TEST(ParseNumberTest, Uint64TakesNoSignSoMinusOneNeverWraps) {
  EXPECT_EQ(ParseUint64("18446744073709551615"), kUint64Max);
  EXPECT_EQ(ParseUint64("18446744073709551616"), std::nullopt);
  EXPECT_EQ(ParseUint64("-1"), std::nullopt);
  EXPECT_EQ(ParseUint64("-0"), std::nullopt);
  EXPECT_EQ(ParseUint64("+1"), std::nullopt);
}

TEST(ParseNumberTest, HexIsDigitsOfEitherCaseOnly) {
  EXPECT_EQ(ParseHex64("0"), 0u);
  EXPECT_EQ(ParseHex64("ff"), 255u);
  EXPECT_EQ(ParseHex64("FF"), 255u);
  EXPECT_EQ(ParseHex64("0123456789abcdef"), 0x0123456789ABCDEFull);
  EXPECT_EQ(ParseHex64("ffffffffffffffff"), kUint64Max);
  EXPECT_EQ(ParseHex64("010"), 16u);
  EXPECT_EQ(ParseHex64("10000000000000000"), std::nullopt);  // 2^64
  for (std::string_view text :
       {"", "0x10", "0X10", "-1", "+1", " 1", "1 ", "g", "1g", "-000000000000001"}) {
    EXPECT_EQ(ParseHex64(text), std::nullopt) << "'" << text << "'";
  }
}

TEST(ParseNumberTest, DoublesAreDecimalWithAnOptionalExponent) {
  EXPECT_EQ(ParseDouble("0"), 0.0);
  EXPECT_EQ(ParseDouble("1.25"), 1.25);
  EXPECT_EQ(ParseDouble("+1.25"), 1.25);
  EXPECT_EQ(ParseDouble("-1.25"), -1.25);
  EXPECT_EQ(ParseDouble("5."), 5.0);
  EXPECT_EQ(ParseDouble(".5"), 0.5);
  EXPECT_EQ(ParseDouble("-.5"), -0.5);
  EXPECT_EQ(ParseDouble("1e-05"), 1e-05);
  EXPECT_EQ(ParseDouble("2E3"), 2000.0);
  EXPECT_EQ(ParseDouble("2e+3"), 2000.0);
  EXPECT_EQ(ParseDouble("0.1"), 0.1);  // the nearest double, as the compiler reads it
  EXPECT_EQ(ParseDouble("1.7976931348623157e308"), std::numeric_limits<double>::max());
  EXPECT_TRUE(std::signbit(*ParseDouble("-0")));
  for (std::string_view text : {".", "e5", "1e", "1e+", "1.2.3", "0x1p3", "0x10", "1d"}) {
    EXPECT_EQ(ParseDouble(text), std::nullopt) << text;
  }
}

TEST(ParseNumberTest, DoublesOutOfRangeAreRefusedNotRounded) {
  EXPECT_EQ(ParseDouble("1e400"), std::nullopt);
  EXPECT_EQ(ParseDouble("-1e400"), std::nullopt);
  EXPECT_EQ(ParseDouble("1e400", NonFinite::kAccept), std::nullopt);  // not inf
  EXPECT_EQ(ParseDouble("1e-400"), std::nullopt);                     // not zero
  EXPECT_EQ(ParseDouble("0e-400"), 0.0);                              // zero is zero
  EXPECT_GT(*ParseDouble("4e-320"), 0.0);  // subnormal, but not zero
}

TEST(ParseNumberTest, NonFiniteOnlyWhenAsked) {
  for (std::string_view text : {"inf", "-inf", "+inf", "INF", "infinity", "Infinity",
                                "nan", "-nan", "NaN", "nan(1)"}) {
    EXPECT_EQ(ParseDouble(text), std::nullopt) << text;
    EXPECT_TRUE(ParseDouble(text, NonFinite::kAccept).has_value()) << text;
  }
  EXPECT_EQ(ParseDouble("inf", NonFinite::kAccept),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(ParseDouble("-inf", NonFinite::kAccept),
            -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(*ParseDouble("nan", NonFinite::kAccept)));
  for (std::string_view text : {"in", "infx", "nanx", "+-inf", " inf"}) {
    EXPECT_EQ(ParseDouble(text, NonFinite::kAccept), std::nullopt) << text;
  }
}

TEST(ParseNumberTest, ReadsAViewWithoutTheCharactersAfterIt) {
  const std::string text = "12345";
  EXPECT_EQ(ParseInt64(std::string_view(text).substr(0, 2)), 12);
  EXPECT_EQ(ParseDouble(std::string_view(text).substr(1, 3)), 234.0);
  EXPECT_EQ(ParseUint64(std::string_view(text).substr(5)), std::nullopt);
}

std::string MessageOf(void (*call)()) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(ParseNumberTest, ThrowingFormsNameWhatWasParsedAndWhatIsAllowed) {
  EXPECT_EQ(ParseInt64OrThrow("-7", "x"), -7);
  EXPECT_EQ(ParseUint64OrThrow("7", "x"), 7u);
  EXPECT_EQ(ParseHex64OrThrow("7f", "x"), 127u);
  EXPECT_EQ(ParseDoubleOrThrow("0.5", "x"), 0.5);
  EXPECT_EQ(ParseDoubleOrThrow("inf", "x", NonFinite::kAccept),
            std::numeric_limits<double>::infinity());

  EXPECT_EQ(MessageOf([] { ParseInt64OrThrow("1.5", "option 'pairs'"); }),
            "option 'pairs' must be a whole number from -9223372036854775808 to "
            "9223372036854775807, got '1.5'");
  EXPECT_EQ(MessageOf([] { ParseUint64OrThrow("-1", "--seed"); }),
            "--seed must be a whole number from 0 to 18446744073709551615, got '-1'");
  EXPECT_EQ(MessageOf([] { ParseHex64OrThrow("0x1", "hash"); }),
            "hash must be a hex number from 0 to ffffffffffffffff (digits 0-9, a-f, A-F; "
            "no sign, no 0x), got '0x1'");
  EXPECT_EQ(MessageOf([] { ParseDoubleOrThrow("nan", "k1"); }),
            "k1 must be a finite decimal number, got 'nan'");
  EXPECT_EQ(MessageOf([] { ParseDoubleOrThrow("1.5x", "min", NonFinite::kAccept); }),
            "min must be a decimal number, inf or nan, got '1.5x'");
}

}  // namespace
}  // namespace pitchlab
