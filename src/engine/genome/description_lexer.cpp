#include "engine/genome/description_lexer.h"

#include <cstdio>

#include "engine/util/text_checks.h"

namespace forage {
namespace {

bool IsWordStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsWordChar(char c) {
  return IsWordStart(c) || (c >= '0' && c <= '9') || c == '-';
}
bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}

}  // namespace

std::string_view Describe(TokenKind kind) {
  switch (kind) {
    case TokenKind::kWord:
      return "a word";
    case TokenKind::kNumber:
      return "a number";
    case TokenKind::kString:
      return "a quoted string";
    case TokenKind::kDotDot:
      return "'..'";
    case TokenKind::kColon:
      return "':'";
    case TokenKind::kOpenBrace:
      return "'{'";
    case TokenKind::kCloseBrace:
      return "'}'";
    case TokenKind::kEndOfLine:
      return "the end of the line";
  }
  return "a token";
}

Result<std::vector<Token>> LexDescription(std::string_view text, std::string_view source_name) {
  std::vector<Token> tokens;
  int line = 1;
  size_t line_start = 0;
  size_t i = 0;
  auto error = [&](size_t at, const std::string& what) {
    return Status::InvalidInput(std::string(source_name) + ":" + std::to_string(line) + ":" +
                                std::to_string(at - line_start + 1) + ": " + what);
  };
  auto push = [&](TokenKind kind, std::string token_text, size_t at) {
    tokens.push_back({kind, std::move(token_text), line, static_cast<int>(at - line_start + 1)});
  };

  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      push(TokenKind::kEndOfLine, "", i);
      ++i;
      ++line;
      line_start = i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '#') {
      size_t end = text.find('\n', i);
      if (end == std::string_view::npos) end = text.size();
      if (size_t bad = FirstInvalidUtf8(text.substr(i, end - i)); bad != std::string_view::npos) {
        return error(i + bad, "invalid UTF-8 in a comment");
      }
      if (size_t nul = text.substr(i, end - i).find('\0'); nul != std::string_view::npos) {
        return error(i + nul, "NUL byte in a comment: this looks like a binary file");
      }
      i = end;
      continue;
    }
    if (IsWordStart(c)) {
      size_t start = i;
      while (i < text.size() && IsWordChar(text[i])) ++i;
      push(TokenKind::kWord, std::string(text.substr(start, i - start)), start);
      continue;
    }
    if (IsDigit(c) || ((c == '-' || c == '+') && i + 1 < text.size() && IsDigit(text[i + 1]))) {
      // digits [. digits] [e [sign] digits]; a '.' must be followed by a digit, so that
      // "0..1" lexes as 0, '..', 1.
      size_t start = i;
      ++i;
      while (i < text.size() && IsDigit(text[i])) ++i;
      if (i + 1 < text.size() && text[i] == '.' && IsDigit(text[i + 1])) {
        ++i;
        while (i < text.size() && IsDigit(text[i])) ++i;
      }
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < text.size() && IsDigit(text[j])) {
          i = j;
          while (i < text.size() && IsDigit(text[i])) ++i;
        }
      }
      if (i < text.size() && (IsWordChar(text[i]) || text[i] == ',')) {
        size_t end = i;
        while (end < text.size() &&
               (IsWordChar(text[end]) || text[end] == ',' || text[end] == '.')) {
          ++end;
        }
        return error(start, "'" + std::string(text.substr(start, end - start)) +
                                "' is not a number (numbers look like 12, -0.5 or 1e-3, "
                                "with '.' as the decimal point)");
      }
      push(TokenKind::kNumber, std::string(text.substr(start, i - start)), start);
      continue;
    }
    if (c == '"') {
      size_t start = i++;
      while (i < text.size() && text[i] != '"' && text[i] != '\n') {
        if (static_cast<unsigned char>(text[i]) < 0x20 ||
            static_cast<unsigned char>(text[i]) > 0x7e) {
          return error(i, "strings hold printable ASCII only");
        }
        ++i;
      }
      if (i >= text.size() || text[i] != '"') return error(start, "unterminated string");
      push(TokenKind::kString, std::string(text.substr(start + 1, i - start - 1)), start);
      ++i;
      continue;
    }
    if (c == '.' && i + 1 < text.size() && text[i + 1] == '.') {
      push(TokenKind::kDotDot, "..", i);
      i += 2;
      continue;
    }
    if (c == ':') {
      push(TokenKind::kColon, ":", i);
      ++i;
      continue;
    }
    if (c == '{') {
      push(TokenKind::kOpenBrace, "{", i);
      ++i;
      continue;
    }
    if (c == '}') {
      push(TokenKind::kCloseBrace, "}", i);
      ++i;
      continue;
    }

    const auto byte = static_cast<unsigned char>(c);
    if (byte == 0) return error(i, "NUL byte: this looks like a binary file, not a description");
    if (byte < 0x20 || byte > 0x7e) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", byte);
      return error(
          i, std::string("unexpected byte ") + hex + " (descriptions are ASCII outside comments)");
    }
    if (c == ',') return error(i, "unexpected ',' (numbers use '.' as the decimal point)");
    return error(i, std::string("unexpected character '") + c + "'");
  }
  push(TokenKind::kEndOfLine, "", i);
  return tokens;
}

}  // namespace forage
