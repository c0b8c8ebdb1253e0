#pragma once
#include <istream>
#include <string>

namespace hf {

// The first line of an INI stream that is neither blank, a '#' comment, a [section] nor a
// `key = value`, as "line N: 'TEXT' is neither ...", its text made printable; "" when every
// line is one of those. Boost's parser refuses such a line too, but names neither the line's
// number nor its bytes in a form a terminal shows. Rewinds the stream.
std::string first_malformed_ini_line(std::istream& in);

}  // namespace hf
