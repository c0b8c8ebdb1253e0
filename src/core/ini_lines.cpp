#include "core/ini_lines.hpp"

#include "core/printable_text.hpp"

namespace hf {

std::string first_malformed_ini_line(std::istream& in) {
  std::string line, found;
  for (std::size_t number = 1; found.empty() && std::getline(in, line); ++number) {
    // As Boost reads a line: '#' to its end is a comment, then blanks are trimmed.
    const std::string text = line.substr(0, line.find('#'));
    const auto b = text.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    const auto e = text.find_last_not_of(" \t\r");
    const bool section = text[b] == '[' && text[e] == ']';
    if (!section && text.find('=') == std::string::npos)
      found = "line " + std::to_string(number) + ": '" + printable(text.substr(b, e - b + 1)) +
              "' is neither [section] nor key = value";
  }
  in.clear();
  in.seekg(0);
  return found;
}

}  // namespace hf
