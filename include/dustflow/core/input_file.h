#pragma once
// Reading an input text file whole, refusing by name what is not a regular file of bounded
// size: a folder, a device (/dev/zero), a FIFO or a socket, or a file over the limit.
#include <cstddef>
#include <string>

namespace dustflow {

/// The largest text input read whole besides the configuration and `.lnk` tables (PLUTO
/// `grid.out` and dump lists, ASCII radiation-field tables) [bytes]: 256 MiB.
inline constexpr std::size_t kMaxTextInputBytes = std::size_t(256) << 20;

/// Throws InputError naming `path` and `what` unless `path` is a regular file (missing, a
/// folder, a device, FIFO or socket: each said so).
void requireRegularFile(const std::string& path, const std::string& what);

/// The content of the regular file `path`. Throws InputError naming `path` and `what` (e.g.
/// "an optical-constants (.lnk) table") when it is missing, a folder, not a regular file, or
/// larger than `max_bytes`.
std::string readInputFile(const std::string& path, const std::string& what, std::size_t max_bytes);

/// "<size> bytes, digest <16 hex digits>" of the file `path` (a 64-bit FNV-1a over its bytes,
/// read in 1 MiB blocks), or "not a readable regular file". What a run journal records of each
/// file the run reads, so that a resume can tell that one changed.
std::string fileStamp(const std::string& path);

}  // namespace dustflow
