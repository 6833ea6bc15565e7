// How an operation's Lua line writes its strings and numbers. A saved procedure
// must read back as exactly the operations it records, so every number is the
// shortest text that Lua's tonumber turns into the same double.
#pragma once

#include <string>

namespace reconsim {

// `text` as a Lua string literal (quotes, backslashes and control bytes escaped).
std::string lua_quoted(const std::string& text);

// Numbers as the procedure prints them: the shortest text that reads back
// (as Lua's tonumber does) as exactly `value`.
std::string lua_number(double value);
// An angle in radians as degrees: the shortest text t with
// degrees_to_radians(tonumber(t)) == radians, when there is one among the doubles
// next to the exact conversion (always for an angle that came from degrees);
// otherwise the nearest degrees at 17 significant digits.
std::string lua_degrees(double radians);

}  // namespace reconsim
