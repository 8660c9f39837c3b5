// Checks every text reader runs before it parses.
#pragma once

#include <string>
#include <string_view>

namespace forage {

// Offset of the first byte that does not belong to well-formed UTF-8, or npos.
size_t FirstInvalidUtf8(std::string_view text);

// Offset of the first control character (C0, DEL, or C1 as UTF-8), or npos. Names must have
// none: printed raw they could move the cursor or clear a terminal, and a newline breaks
// every line-oriented format a name is written into.
size_t FirstControlCharacter(std::string_view text);

// The text with every control character written as an escape (\n, \t, \x1b, \u0085),
// for printing text a user or a store supplied. `keep_newlines` leaves '\n' as it is.
std::string EscapeControl(std::string_view text, bool keep_newlines = false);

// The text as XML or HTML text or double-quoted attribute value (SVG, the server's pages):
// & < > " escaped, control characters other than newline and tab dropped (XML 1.0 cannot
// hold them).
std::string XmlEscaped(std::string_view text);

// A JSON string literal: control characters, quotes and backslashes escaped, and '<' too, so
// that the text can stand inside an HTML script element (the viewer pages).
std::string JsonString(const std::string& text);

// "a name" check for config values: an error message naming `where`, or "" when fine.
std::string ControlCharacterProblem(std::string_view text, const std::string& where);

}  // namespace forage
