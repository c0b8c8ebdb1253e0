#pragma once
#include <string>

namespace hf {

// Now, in UTC, as ISO 8601 to the second ("2026-12-17T18:02:36Z"): the time stamps of the
// sweep's state and submission records, comparable as text.
std::string utc_now();

}  // namespace hf
