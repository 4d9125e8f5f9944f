// read_text_file: an input file's whole text, with the mistakes users make named as such: a
// folder or a device given as the file, a file that cannot be opened or read, and a file above
// the size limit (input is never read without bound). Errors are InputErrors "PATH: what".
#pragma once

#include <cstddef>
#include <string>

namespace dropgrid {

/// Largest input file read: 1 GiB (a 10⁶-DOF model is about 50 MB).
inline constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;

/// Reads `path`; `what` names the file's role in errors ("model file").
std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes = kMaxInputBytes);

}  // namespace dropgrid
