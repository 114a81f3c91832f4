// SPDX-License-Identifier: LGPL-3.0-or-later
#include "meshio/FoamTokenizer.hpp"

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace couplet::fluid::meshio {
namespace {

bool isPunctuation(char c) { return std::strchr("(){}[];", c) != nullptr && c != '\0'; }

bool isNumberStart(const std::string &text)
{
  const char c0 = text[0];
  if (std::isdigit(static_cast<unsigned char>(c0)))
    return true;
  if ((c0 == '-' || c0 == '+' || c0 == '.') && text.size() > 1)
    return std::isdigit(static_cast<unsigned char>(text[1])) || (text[1] == '.' && text.size() > 2);
  return false;
}

} // namespace

FoamTokenizer::FoamTokenizer(std::string text, std::string file)
    : _text(std::move(text)), _file(std::move(file))
{
}

const FoamToken &FoamTokenizer::peek()
{
  if (!_hasPeeked) {
    _peeked = scan();
    _hasPeeked = true;
  }
  return _peeked;
}

FoamToken FoamTokenizer::next()
{
  peek();
  _hasPeeked = false;
  return std::move(_peeked);
}

bool FoamTokenizer::peekIs(char punctuation)
{
  const FoamToken &t = peek();
  return t.kind == FoamToken::Kind::Punctuation && t.text[0] == punctuation;
}

FoamToken FoamTokenizer::scan()
{
  const std::size_t n = _text.size();
  // White space and comments.
  while (_pos < n) {
    const char c = _text[_pos];
    if (c == '\n') {
      ++_line;
      ++_pos;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++_pos;
    } else if (c == '/' && _pos + 1 < n && _text[_pos + 1] == '/') {
      while (_pos < n && _text[_pos] != '\n')
        ++_pos;
    } else if (c == '/' && _pos + 1 < n && _text[_pos + 1] == '*') {
      const int startLine = _line;
      _pos += 2;
      while (_pos + 1 < n && !(_text[_pos] == '*' && _text[_pos + 1] == '/')) {
        if (_text[_pos] == '\n')
          ++_line;
        ++_pos;
      }
      if (_pos + 1 >= n)
        throw FluidError(SourceLine{_file, startLine},
                         "the comment opened here with /* is never closed; add */");
      _pos += 2;
    } else {
      break;
    }
  }
  FoamToken token;
  token.line = _line;
  if (_pos >= n)
    return token; // End
  const char c = _text[_pos];
  if (isPunctuation(c)) {
    token.kind = FoamToken::Kind::Punctuation;
    token.text = std::string(1, c);
    ++_pos;
    return token;
  }
  if (c == '"') {
    token.kind = FoamToken::Kind::String;
    ++_pos;
    while (_pos < n && _text[_pos] != '"') {
      if (_text[_pos] == '\\' && _pos + 1 < n)
        ++_pos;
      if (_text[_pos] == '\n')
        ++_line;
      token.text += _text[_pos++];
    }
    if (_pos >= n)
      throw FluidError(SourceLine{_file, token.line}, "the string opened here with \" is never closed");
    ++_pos;
    return token;
  }
  const std::size_t start = _pos;
  while (_pos < n && !std::isspace(static_cast<unsigned char>(_text[_pos])) && !isPunctuation(_text[_pos]) &&
         _text[_pos] != '"' && !(_text[_pos] == '/' && _pos + 1 < n && (_text[_pos + 1] == '/' || _text[_pos + 1] == '*')))
    ++_pos;
  token.text = _text.substr(start, _pos - start);
  token.kind = isNumberStart(token.text) ? FoamToken::Kind::Number : FoamToken::Kind::Word;
  return token;
}

std::string FoamTokenizer::describe(const FoamToken &token)
{
  switch (token.kind) {
  case FoamToken::Kind::End:
    return "end of file";
  case FoamToken::Kind::String:
    return "\"" + token.text + "\"";
  default:
    return "'" + token.text + "'";
  }
}

void FoamTokenizer::fail(const FoamToken &token, const std::string &message) const
{
  throw FluidError(where(token), message);
}

void FoamTokenizer::expect(char punctuation, const std::string &context)
{
  const FoamToken t = next();
  if (t.kind != FoamToken::Kind::Punctuation || t.text[0] != punctuation)
    fail(t, std::string("expected '") + punctuation + "' " + context + ", found " + describe(t));
}

int FoamTokenizer::label(const std::string &what)
{
  const FoamToken t = next();
  int value = 0;
  const char *begin = t.text.data();
  const char *end = begin + t.text.size();
  if (t.kind == FoamToken::Kind::Number && !t.text.empty() && t.text[0] == '+')
    ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (t.kind != FoamToken::Kind::Number || ec != std::errc() || ptr != end)
    fail(t, "expected " + what + " (an integer), found " + describe(t));
  return value;
}

double FoamTokenizer::scalar(const std::string &what)
{
  const FoamToken t = next();
  char *end = nullptr;
  const double value = t.kind == FoamToken::Kind::Number ? std::strtod(t.text.c_str(), &end) : 0.0;
  if (t.kind != FoamToken::Kind::Number || end != t.text.c_str() + t.text.size())
    fail(t, "expected " + what + " (a number), found " + describe(t));
  return value;
}

std::string FoamTokenizer::word(const std::string &what)
{
  const FoamToken t = next();
  if (t.kind != FoamToken::Kind::Word)
    fail(t, "expected " + what + " (a word), found " + describe(t));
  return t.text;
}

} // namespace couplet::fluid::meshio
