#pragma once
// Writing result files so that nothing partially written looks complete: the bytes go to a
// temporary file next to the target, which is then renamed over it. A target that exists and
// is not a regular file (/dev/stdout, a pipe, a terminal) is written in place instead, never
// replaced. Failures throw ResourceError (exit 4) naming the file.
#include <string>
#include <string_view>

namespace vo {

void write_file_atomically(const std::string& path, std::string_view bytes);

} // namespace vo
