/// @file
/// Checks for text that becomes part of a file name or reaches another program: a scenario
/// name (the folder `out/<name>`), an output path. Each check returns what is wrong, in a
/// few words, or an empty string when the text is fine.
#pragma once

#include <string>

namespace auvlos::sim {

/// Empty when `text` is valid UTF-8 (no overlong forms, no surrogates, at most U+10FFFF),
/// else where and what the first bad byte is, e.g. "invalid UTF-8 at byte 3".
std::string utf8Problem(const std::string& text);

/// Empty when `name` can be one file-name component: not empty, not "." or "..", no path
/// separator '/', no NUL or other control character (U+0000-U+001F, U+007F), valid UTF-8.
/// Else the first problem, e.g. "contains a path separator '/' at byte 2".
std::string fileNameProblem(const std::string& name);

/// Empty when `path` can name a file or folder: not empty, no NUL or other control
/// character, valid UTF-8 ('/' is allowed). Else the first problem.
std::string pathProblem(const std::string& path);

/// `text` on one line for a message: control characters and bytes of invalid UTF-8 written
/// as escapes (\n, \t, \r, \xNN), cut after `max_bytes` with "...".
std::string printable(const std::string& text, std::size_t max_bytes = 200);

}  // namespace auvlos::sim
