// Spec strings: parsing, nesting, the canonical form, and error columns.
#include "strategies/core/spec.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace pitchlab {
namespace {

// The message of the std::invalid_argument ParseSpec throws for `text` ("" if none).
std::string ParseError(const std::string& text) {
  try {
    ParseSpec(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SpecTest, ParsesBareNameAndEmptyParentheses) {
  for (const char* text : {"chaser", "chaser()", "  chaser ( )  "}) {
    const Spec s = ParseSpec(text);
    EXPECT_EQ(s.name, "chaser") << text;
    EXPECT_TRUE(s.args.empty()) << text;
    EXPECT_EQ(s.ToString(), "chaser") << text;
  }
}

TEST(SpecTest, ParsesArgumentsAsTextInOrder) {
  const Spec s =
      ParseSpec("principle(k1=0.8,possession_distance=0.09,n=-3,e=1e-3,b=true)");
  EXPECT_EQ(s.name, "principle");
  ASSERT_EQ(s.args.size(), 5u);
  EXPECT_EQ(s.args[0].key, "k1");
  EXPECT_EQ(s.args[0].text, "0.8");
  EXPECT_EQ(s.args[1].key, "possession_distance");
  EXPECT_EQ(s.args[1].text, "0.09");
  EXPECT_EQ(s.args[2].text, "-3");
  EXPECT_EQ(s.args[3].text, "1e-3");
  EXPECT_EQ(s.args[4].text, "true");
  EXPECT_FALSE(s.args[0].nested.has_value());
  ASSERT_NE(s.Find("e"), nullptr);
  EXPECT_EQ(s.Find("e")->text, "1e-3");
  EXPECT_EQ(s.Find("missing"), nullptr);
}

TEST(SpecTest, RecordsColumns) {
  const Spec s = ParseSpec("principle(k1=0.8, x = 2)");
  EXPECT_EQ(s.column, 1);
  EXPECT_EQ(s.args[0].key_column, 11);
  EXPECT_EQ(s.args[0].value_column, 14);
  EXPECT_EQ(s.args[1].key_column, 19);
  EXPECT_EQ(s.args[1].value_column, 23);
}

TEST(SpecTest, ParsesNestedSpecs) {
  const std::string text = "wrapper(inner=chaser(x=1,deeper=idle()),after=2)";
  const Spec s = ParseSpec(text);
  ASSERT_EQ(s.args.size(), 2u);
  ASSERT_TRUE(s.args[0].nested.has_value());
  const Spec& inner = *s.args[0].nested;
  EXPECT_EQ(inner.name, "chaser");
  EXPECT_EQ(inner.column, static_cast<int>(text.find("chaser")) + 1);
  ASSERT_EQ(inner.args.size(), 2u);
  EXPECT_EQ(inner.args[0].text, "1");
  EXPECT_EQ(inner.args[0].key_column, static_cast<int>(text.find("x=")) + 1);
  ASSERT_TRUE(inner.args[1].nested.has_value());
  EXPECT_EQ(inner.args[1].nested->name, "idle");
  EXPECT_EQ(s.args[1].text, "2");
  // A bare name stays a scalar: whether it is a strategy is for the parameter table.
  EXPECT_FALSE(ParseSpec("wrapper(inner=idle)").args[0].nested.has_value());
}

TEST(SpecTest, ParsesStringsAndPaths) {
  const Spec s = ParseSpec(
      R"x(s(params=results/tune_principle/best.toml,a="x, y (z)",b='it\'s',c="q\"\\"))x");
  EXPECT_EQ(s.args[0].text, "results/tune_principle/best.toml");
  EXPECT_FALSE(s.args[0].quoted);
  EXPECT_EQ(s.args[1].text, "x, y (z)");
  EXPECT_TRUE(s.args[1].quoted);
  EXPECT_EQ(s.args[2].text, "it's");
  EXPECT_EQ(s.args[3].text, "q\"\\");
  EXPECT_EQ(ParseSpec(R"(s(e=""))").args[0].text, "");
}

TEST(SpecTest, CanonicalFormDropsWhitespaceAndQuotesOnlyWhenNeeded) {
  EXPECT_EQ(ParseSpec(" a ( x = 1 , y = chaser ( z = true ) , w = b() ) ").ToString(),
            "a(x=1,y=chaser(z=true),w=b)");
  EXPECT_EQ(ParseSpec(R"(a(s="plain",t="two words",u='it"s',v=""))").ToString(),
            R"(a(s=plain,t="two words",u="it\"s",v=""))");
  EXPECT_EQ(FormatSpecScalar("a=b"), R"("a=b")");
  EXPECT_EQ(FormatSpecScalar("back\\slash"), R"("back\\slash")");
  EXPECT_EQ(FormatSpecScalar("-1.5e-3"), "-1.5e-3");
}

TEST(SpecTest, CanonicalTextRoundTrips) {
  for (const char* text : {
           "idle",
           "principle(k1=0.8,possession_distance=0.09)",
           "w(inner=w(inner=chaser(x=1),label=\"a, b\"),n=-2)",
           R"(s(a="x) y",b='q\'',c="\\",d=path/to/f.toml,e=""))",
           "n(a=1e-3,b=+2,c=-0.0,d=true,e=false)",
       }) {
    const Spec first = ParseSpec(text);
    const std::string canonical = first.ToString();
    const Spec second = ParseSpec(canonical);
    EXPECT_EQ(first, second) << text << " -> " << canonical;
    EXPECT_EQ(second.ToString(), canonical) << text;
  }
}

TEST(SpecTest, ReportsTheColumnOfEachError) {
  EXPECT_EQ(ParseError("principle(k1=)"),
            "spec 'principle(k1=)': expected a value after 'k1=' at column 14");
  EXPECT_EQ(ParseError("principle(k1=,x=1)"),
            "spec 'principle(k1=,x=1)': expected a value after 'k1=' at column 14");

  struct Case {
    const char* text;
    const char* fragment;
    int column;
  };
  const Case cases[] = {
      {"", "expected a strategy name", 1},
      {"   ", "expected a strategy name", 4},
      {"9lives", "expected a strategy name", 1},
      {"chaser-2", "unexpected '-' in the name 'chaser'", 7},
      {"chaser(", "expected a parameter name in 'chaser(...)', found the end", 8},
      {"chaser(,x=1)", "expected a parameter name", 8},
      {"chaser(x=1,)", "expected a parameter name", 12},
      {"chaser(k1 0.5)", "expected '=' after 'k1', found '0'", 11},
      {"chaser(k1)", "expected '=' after 'k1', found ')'", 10},
      {"chaser(k1=1", "expected ',' or ')' after the value of 'k1', found the end", 12},
      {"chaser(k1=1 2)", "expected ',' or ')' after the value of 'k1', found '2'", 13},
      {"chaser(k1=1,k1=2)", "parameter 'k1' given twice (first at column 8)", 13},
      {"chaser(x=\"abc)", "unterminated string (opened at column 10)", 15},
      {R"(chaser(x="a\q"))", "unknown escape '\\q'", 12},
      {"chaser(x=1.5(y=1))", "'1.5' is not a strategy name, so it cannot take '('", 13},
      {"chaser)", "unexpected ')' after the spec", 7},
      {"chaser x", "unexpected 'x' after the spec", 8},
      {"w(inner=c(x=))", "expected a value after 'x='", 13},
      {"w(inner=c(x=1)", "expected ',' or ')' after the value of 'inner'", 15},
  };
  for (const Case& c : cases) {
    const std::string message = ParseError(c.text);
    EXPECT_NE(message.find(c.fragment), std::string::npos)
        << "spec '" << c.text << "': " << message;
    const std::string where = " at column " + std::to_string(c.column);
    EXPECT_TRUE(message.ends_with(where)) << "spec '" << c.text << "': " << message;
    EXPECT_TRUE(message.starts_with("spec '" + std::string(c.text) + "': ")) << message;
  }
}

TEST(SpecTest, IdentifiersAreLettersDigitsAndUnderscores) {
  EXPECT_TRUE(IsIdentifier("k1"));
  EXPECT_TRUE(IsIdentifier("_x"));
  EXPECT_TRUE(IsIdentifier("simurosot_default"));
  EXPECT_FALSE(IsIdentifier(""));
  EXPECT_FALSE(IsIdentifier("1k"));
  EXPECT_FALSE(IsIdentifier("a-b"));
  EXPECT_FALSE(IsIdentifier("a.b"));
}

}  // namespace
}  // namespace pitchlab
