// InputError: a problem with an input file, already formatted as one line
// "FILE:LINE:COLUMN: KEY: what is wrong" (LINE and COLUMN 1-based; absent when unknown). Errors
// made from a file's location also keep their parts (the Python module raises them as
// dropgrid.ModelError with .file, .line, .key); others have only the line.
#pragma once

#include <stdexcept>
#include <string>

namespace dropgrid {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  InputError(const std::string& what, std::string file, int line, int column, std::string key, std::string message)
      : std::runtime_error(what), file_(std::move(file)), line_(line), column_(column), key_(std::move(key)),
        message_(std::move(message)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 0 = unknown
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  /// What is wrong, without file, line and key (the whole line when the parts are unknown).
  std::string message() const { return message_.empty() ? what() : message_; }

 private:
  std::string file_;
  int line_ = 0, column_ = 0;
  std::string key_, message_;
};

}  // namespace dropgrid
