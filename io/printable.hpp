// printable: text from a user's file made safe to echo on one terminal line. Control characters
// (newlines, NUL, ESC and the rest of C0, DEL, the C1 range) become escapes such as \n, \0,
// \x1b or \u009b, and bytes that are not UTF-8 become \xNN; everything else, including
// backslashes and any valid UTF-8, is kept. Applying it twice changes nothing more.
#pragma once

#include <string>
#include <string_view>

namespace dropgrid {

std::string printable(std::string_view text);

}  // namespace dropgrid
