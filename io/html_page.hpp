// Pieces of dropgrid's self-contained HTML pages (the run, sweep and design reports): text
// escaping, numbers, tables, inline SVG and the one style sheet.
#pragma once

#include <string>
#include <vector>

namespace dropgrid::html {

/// `s` with &, <, > and " escaped.
std::string escape(const std::string& s);

/// `v` with `digits` significant digits.
std::string num(double v, int digits = 4);

/// A table with a header row (none: a two-column table of facts); `rows` already escaped.
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::string& note = "");

/// The <svg> element of an SVG file's text (its XML prolog dropped); empty without one.
std::string strip_prolog(const std::string& svg);

extern const char* const kStyle;

}  // namespace dropgrid::html
