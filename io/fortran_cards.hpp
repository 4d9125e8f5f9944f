// Punched cards read as a FORTRAN IV program reads them: fixed columns by a FORMAT of I and F
// edit descriptors ("2I10,2F20.4", "16I5"), blanks read as zeros (a card's empty field is 0,
// "12   " in an I5 field is 12000, as on the CDC 6600), an F field without a decimal point
// taking its last d digits as decimals, a list longer than the format going on to the next card
// with the format from its start. One line of the text is one card of at most 80 columns.
// Errors (InputError) name the file, the card's number and its columns.
#pragma once

#include <string>
#include <vector>

namespace dropgrid {

class FortranCards {
 public:
  /// The cards of `text`; `file` names them in messages.
  FortranCards(const std::string& text, std::string file);

  /// Reads `count` values by `format` from the next card(s); `what` says in a message what was
  /// expected there ("the member cards (NJ1, NJ2, AI, SL)"). Integers come back as doubles.
  std::vector<double> read(const std::string& format, int count, const std::string& what);
  /// The same for integers.
  std::vector<int> read_integers(const std::string& format, int count, const std::string& what);
  /// A counted list, READ (N, (V(I), I=1,N)): its first integer N, then N more; the N values.
  std::vector<int> read_counted(const std::string& format, const std::string& what);

  /// The number of the card read last (1-based), and whether any are left.
  int card() const { return next_; }
  bool at_end() const { return next_ >= static_cast<int>(cards_.size()); }
  const std::string& file() const { return file_; }

  /// "FILE: card N: message", for checks of what the cards say.
  [[noreturn]] void fail(int card, const std::string& message) const;

 private:
  struct Field {
    char kind = 'I';  // 'I' or 'F'
    int width = 0, decimals = 0;
  };
  static std::vector<Field> parse_format(const std::string& format);
  double value(int card, int first_column, const Field& f) const;
  std::vector<double> read_list(const std::string& format, int count, bool counted, const std::string& what);

  std::vector<std::string> cards_;
  std::string file_;
  int next_ = 0;
};

}  // namespace dropgrid
