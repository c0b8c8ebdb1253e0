#pragma once
// A reader of the JSON the analysis writes (summary.json), so that a study table can be made again
// from the summaries committed with the study when the points' analysis.h5 files are gone.
// Numbers keep their text as written; null, true and false read as the text "null", "true", "false".
#include <stdexcept>
#include <string>
#include <vector>

namespace hf::analysis {

struct JsonMember;

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  std::string text;                 // a string's value, a number's or literal's text
  std::vector<JsonValue> items;     // an array's
  std::vector<JsonMember> members;  // an object's, in file order
};

// A struct, not a std::pair: clang (libstdc++ 12) refuses a vector of pairs that hold the
// still incomplete JsonValue.
struct JsonMember {
  std::string key;
  JsonValue value;
};

// Throws std::invalid_argument naming the byte offset and what was expected there.
JsonValue parse_json(const std::string& text);

}  // namespace hf::analysis
