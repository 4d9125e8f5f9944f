#include "io/fortran_cards.hpp"

#include <cctype>
#include <cstdlib>
#include <sstream>

#include "core/error.hpp"
#include "io/input_error.hpp"
#include "io/printable.hpp"

namespace dropgrid {

FortranCards::FortranCards(const std::string& text, std::string file) : file_(std::move(file)) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > 80) fail(static_cast<int>(cards_.size()) + 1, "longer than a card's 80 columns");
    cards_.push_back(line);
  }
}

void FortranCards::fail(int card, const std::string& message) const { throw InputError(file_ + ": card " + std::to_string(card) + ": " + message); }

std::vector<FortranCards::Field> FortranCards::parse_format(const std::string& format) {
  std::vector<Field> fields;
  std::istringstream in(format);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t p = 0;
    int repeat = 1;
    if (p < item.size() && std::isdigit(static_cast<unsigned char>(item[p]))) repeat = std::stoi(item, &p);
    Field f;
    f.kind = item.at(p++);
    std::size_t used = 0;
    f.width = std::stoi(item.substr(p), &used);
    p += used;
    if (f.kind == 'F') f.decimals = std::stoi(item.substr(p + 1));
    if ((f.kind != 'I' && f.kind != 'F') || f.width <= 0) throw UsageError("FortranCards: format '" + format + "'");
    for (int r = 0; r < repeat; ++r) fields.push_back(f);
  }
  return fields;
}

double FortranCards::value(int card, int first, const Field& f) const {
  const std::string& line = cards_[static_cast<std::size_t>(card - 1)];
  std::string text = first - 1 < static_cast<int>(line.size()) ? line.substr(static_cast<std::size_t>(first - 1), static_cast<std::size_t>(f.width)) : "";
  text.resize(static_cast<std::size_t>(f.width), ' ');
  const std::string columns = "columns " + std::to_string(first) + "-" + std::to_string(first + f.width - 1);
  auto bad = [&](const std::string& why) -> double {
    fail(card, columns + ": '" + printable(text) + "' " + why + " (" + (f.kind == 'I' ? "I" : "F") + std::to_string(f.width) +
                   (f.kind == 'F' ? "." + std::to_string(f.decimals) : "") + ")");
  };
  // Blanks are zeros; a sign may lead.
  std::string digits;
  for (char c : text) digits += c == ' ' ? '0' : c;
  std::size_t p = 0;
  double sign = 1;
  if (digits[p] == '+' || digits[p] == '-') sign = digits[p++] == '-' ? -1 : 1;
  // A sign after leading blanks: "   -5" reads as -5 (the zeros before it were blanks).
  if (p == 0) {
    const std::size_t s = text.find_first_not_of(' ');
    if (s != std::string::npos && (text[s] == '+' || text[s] == '-')) sign = text[s] == '-' ? -1 : 1, p = s + 1;
  }
  if (f.kind == 'I') {
    long v = 0;
    for (; p < digits.size(); ++p) {
      if (!std::isdigit(static_cast<unsigned char>(digits[p]))) return bad("is not an integer");
      v = 10 * v + (digits[p] - '0');
    }
    return sign * static_cast<double>(v);
  }
  // F: digits, an optional point, an optional exponent (E±dd, D±dd or a bare sign).
  std::string mantissa;
  int after_point = -1, exponent = 0;
  for (; p < digits.size(); ++p) {
    const char c = digits[p];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      mantissa += c;
      if (after_point >= 0) ++after_point;
    } else if (c == '.' && after_point < 0) {
      after_point = 0;
    } else {
      break;
    }
  }
  if (p < digits.size()) {
    std::size_t q = p;
    if (digits[q] == 'E' || digits[q] == 'e' || digits[q] == 'D' || digits[q] == 'd') ++q;
    int esign = 1;
    if (q < digits.size() && (digits[q] == '+' || digits[q] == '-')) esign = digits[q++] == '-' ? -1 : 1;
    if (q == p || q >= digits.size()) return bad("is not a number");
    for (; q < digits.size(); ++q) {
      if (!std::isdigit(static_cast<unsigned char>(digits[q]))) return bad("is not a number");
      exponent = 10 * exponent + (digits[q] - '0');
    }
    exponent *= esign;
  }
  const int decimals = after_point >= 0 ? after_point : f.decimals;
  // The decimal digits and their exponent, rounded once (strtod) as a compiler rounds a literal.
  const std::string literal = (mantissa.empty() ? "0" : mantissa) + "e" + std::to_string(exponent - decimals);
  return sign * std::strtod(literal.c_str(), nullptr);
}

std::vector<double> FortranCards::read(const std::string& format, int count, const std::string& what) {
  return read_list(format, count, false, what);
}

std::vector<int> FortranCards::read_counted(const std::string& format, const std::string& what) {
  std::vector<int> out;
  const std::vector<double> v = read_list(format, 1, true, what);
  for (std::size_t i = 1; i < v.size(); ++i) out.push_back(static_cast<int>(v[i]));
  return out;
}

std::vector<double> FortranCards::read_list(const std::string& format, int count, bool counted, const std::string& what) {
  const std::vector<Field> fields = parse_format(format);
  std::vector<double> values;
  while (static_cast<int>(values.size()) < count) {
    if (at_end()) fail(next_ + 1, "the deck ends where " + what + " (" + format + ") were expected");
    const int card = ++next_;
    int column = 1;
    for (const Field& f : fields) {
      if (static_cast<int>(values.size()) == count) break;
      values.push_back(value(card, column, f));
      if (counted && values.size() == 1) {
        if (values[0] < 0 || values[0] > 100000) fail(card, "columns 1-" + std::to_string(f.width) + ": a count of " + std::to_string(static_cast<long>(values[0])));
        count = 1 + static_cast<int>(values[0]);
      }
      column += f.width;
    }
  }
  return values;
}

std::vector<int> FortranCards::read_integers(const std::string& format, int count, const std::string& what) {
  std::vector<int> out;
  for (double v : read(format, count, what)) out.push_back(static_cast<int>(v));
  return out;
}

}  // namespace dropgrid
