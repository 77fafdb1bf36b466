#pragma once
// Absolute paths inside recorded text (a command line, a summary, an effective configuration)
// rewritten relative to a folder, so that files dustflow writes do not carry the folders of the
// machine that made them.
#include <filesystem>
#include <string>

namespace dustflow {

/// `path` relative to `base` when it is absolute ("/a/b/c" with base "/a/x" -> "../b/c"; the
/// base itself -> "."); a relative path unchanged.
std::string relativeTo(const std::string& path, const std::filesystem::path& base);

/// `text` with every absolute path relative to `base`. An absolute path is a word that starts
/// with '/' at the start of the text or after a blank, a quote or '=', and runs to the next
/// blank, quote, comma, ']' or end of line; other '/' (R*/v0, r^2/pi) are left alone.
std::string relativePathsInText(const std::string& text, const std::filesystem::path& base);

/// A command line to record: the program as its file name when it was called by an absolute
/// path ("/usr/bin/dustflow" -> "dustflow"), every other absolute path relative to `base`.
std::string recordedCommandLine(const std::string& command_line, const std::filesystem::path& base);

}  // namespace dustflow
