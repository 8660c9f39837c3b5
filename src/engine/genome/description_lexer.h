// Tokens of the genome description language. The language is line-oriented: every
// statement is one line, so the lexer reports line ends as tokens.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/util/status.h"

namespace forage {

enum class TokenKind {
  kWord,
  kNumber,
  kString,
  kDotDot,
  kColon,
  kOpenBrace,
  kCloseBrace,
  kEndOfLine
};

struct Token {
  TokenKind kind;
  std::string text;  // the word, the number as written, or the string without quotes
  int line;
  int column;
};

std::string_view Describe(TokenKind kind);

// Splits `text` into tokens; the last token is always kEndOfLine. Refuses bytes that are not
// printable ASCII outside comments, and invalid UTF-8 inside them.
Result<std::vector<Token>> LexDescription(std::string_view text, std::string_view source_name);

}  // namespace forage
