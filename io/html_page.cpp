#include "io/html_page.hpp"

#include <cstdio>

namespace dropgrid::html {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::string& note) {
  std::string t = header.empty() ? "<table class=\"facts\">\n" : "<table>\n<tr>";
  for (const std::string& h : header) t += "<th>" + h + "</th>";
  if (!header.empty()) t += "</tr>\n";
  for (const auto& r : rows) {
    t += "<tr>";
    for (const std::string& c : r) t += "<td>" + c + "</td>";
    t += "</tr>\n";
  }
  t += "</table>\n";
  if (!note.empty()) t += "<p class=\"note\">" + note + "</p>\n";
  return t;
}

std::string strip_prolog(const std::string& svg) {
  const std::size_t p = svg.find("<svg");
  return p == std::string::npos ? std::string() : svg.substr(p);
}

const char* const kStyle = R"(body{font-family:"DejaVu Sans",Arial,sans-serif;margin:2em auto;max-width:1100px;color:#222}
h1{font-size:1.6em;margin-bottom:.2em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:.5em 0}th,td{border:1px solid #bbb;padding:.25em .7em;text-align:right}
th{background:#eef2f7}td:first-child,th:first-child{text-align:left}
.facts td{text-align:left}.facts td:first-child{background:#eef2f7}.warn{background:#fff4e5;border:1px solid #f0a020;padding:.6em 1em}
.ok{background:#eef9ee;border:1px solid #6b6;padding:.6em 1em}.note{color:#666;font-size:.9em}
figure{margin:1em 0}figcaption{color:#444;font-size:.95em}svg{max-width:100%;height:auto})";


}  // namespace dropgrid::html
