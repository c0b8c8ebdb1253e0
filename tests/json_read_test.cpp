// The reader of summary.json (analysis/src/json_read.hpp): what json_text writes reads back exactly
// (strings with every escape, numbers as written, null), and malformed text is refused naming the
// byte where it goes wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "json_read.hpp"
#include "json_text.hpp"

namespace {
using namespace hf::analysis;

TEST(JsonRead, ReadsBackWhatTheAnalysisWrites) {
  const std::string tricky = std::string("a \"quoted\" \\ path\nnext\tcolumn ") + '\x01' + " end";
  const std::string text = "{\n  \"period\": " + json_number(0.5449999999999999) + ",\n  \"none\": " +
                           json_number(NAN) + ",\n  \"label\": " + json_string(tricky) +
                           ",\n  \"config\": {\"contact.kn\": \"1e5\", \"empty\": \"\"},\n  \"list\": [1, -2.5e-3, true, false, []]\n}\n";
  const JsonValue v = parse_json(text);
  ASSERT_EQ(v.kind, JsonValue::Kind::Object);
  ASSERT_EQ(v.members.size(), 5u);
  EXPECT_EQ(v.members[0].key, "period");
  EXPECT_EQ(v.members[0].value.kind, JsonValue::Kind::Number);
  EXPECT_EQ(v.members[0].value.text, "0.545");  // json_number's 12 digits, kept as written
  EXPECT_EQ(v.members[1].value.kind, JsonValue::Kind::Null);
  EXPECT_EQ(v.members[2].value.text, tricky);
  const JsonValue& config = v.members[3].value;
  ASSERT_EQ(config.members.size(), 2u);
  EXPECT_EQ(config.members[0].value.text, "1e5");
  EXPECT_EQ(config.members[1].value.text, "");
  const JsonValue& list = v.members[4].value;
  ASSERT_EQ(list.items.size(), 5u);
  EXPECT_EQ(list.items[1].text, "-2.5e-3");
  EXPECT_EQ(list.items[2].kind, JsonValue::Kind::Bool);
  EXPECT_EQ(list.items[2].text, "true");
  EXPECT_EQ(list.items[3].text, "false");
  EXPECT_EQ(list.items[4].kind, JsonValue::Kind::Array);
  EXPECT_TRUE(list.items[4].items.empty());
  EXPECT_EQ(parse_json("\"caf\\u00e9 \\u20ac\"").text, "caf\xc3\xa9 \xe2\x82\xac");
}

TEST(JsonRead, MalformedTextIsRefusedNamingTheByte) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "at byte 0: expected a value"},
      {"{\"a\": 1,}", "at byte 8: expected a string"},
      {"{\"a\" 1}", "at byte 5: expected ':'"},
      {"[1 2]", "at byte 3: expected ']'"},
      {"\"open", "at byte 5: expected the closing '\"' of a string"},
      {"\"bad \\q\"", "at byte 7: expected an escape"},
      {"{} {}", "at byte 3: expected the end of the text"},
      {"0x10", "expected a decimal number"},
      {"nan", "at byte 0: expected a value"},
      {"\"tab\there\"", "expected no control character inside a string"},
  };
  for (const auto& [text, why] : cases) {
    try {
      parse_json(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << text << ": " << e.what();
    }
  }
  std::string deep(100, '[');
  EXPECT_THROW(parse_json(deep + std::string(100, ']')), std::invalid_argument);
}

}  // namespace
