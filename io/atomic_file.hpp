// Writes a whole file or nothing: the text goes to a temporary name in the same folder, which is
// renamed over the target only once it is completely written and flushed.
#pragma once

#include <string>

namespace dropgrid {

/// Throws InputError naming the path when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace dropgrid
