#pragma once
// Reading an input text file whole, refusing by name what is not a regular file of bounded
// size: a folder, a device (/dev/zero), a FIFO or a socket, or a file over the limit.
#include <cstddef>
#include <string>

namespace dustflow {

/// The content of the regular file `path`. Throws InputError naming `path` and `what` (e.g.
/// "an optical-constants (.lnk) table") when it is missing, a folder, not a regular file, or
/// larger than `max_bytes`.
std::string readInputFile(const std::string& path, const std::string& what, std::size_t max_bytes);

}  // namespace dustflow
