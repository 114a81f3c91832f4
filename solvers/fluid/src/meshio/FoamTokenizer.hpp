// SPDX-License-Identifier: LGPL-3.0-or-later
#pragma once
#include "util/FluidError.hpp"

#include <cstddef>
#include <string>

namespace couplet::fluid::meshio {

/// One token of an OpenFOAM ASCII file.
struct FoamToken {
  enum class Kind {
    Word,        ///< a keyword or value: type, List<word>, nFaces, wall
    Number,      ///< a word that starts like a number: 12, -0.5, 1e-3
    Punctuation, ///< one of ( ) { } [ ] ;
    String,      ///< "quoted", without the quotes
    End          ///< end of the file
  };
  Kind kind = Kind::End;
  std::string text;
  int line = 0;
};

/// Splits the text of an OpenFOAM ASCII file into tokens, skipping white space and the
/// // and /* */ comments, and keeping the line of each token for messages
/// ("constant/polyMesh/faces:23: ..."). The typed readers (label, scalar, expect) throw
/// FluidError naming file:line and what was expected.
class FoamTokenizer {
public:
  /// @param text the whole file; @param file its name in messages
  FoamTokenizer(std::string text, std::string file);

  const FoamToken &peek();
  FoamToken next();
  bool atEnd() { return peek().kind == FoamToken::Kind::End; }
  bool peekIs(char punctuation);

  /// Consumes @p punctuation or throws "expected '(' <context>, found ...".
  void expect(char punctuation, const std::string &context);
  /// A label (integer) or a throw naming @p what.
  int label(const std::string &what);
  /// A floating-point number or a throw naming @p what.
  double scalar(const std::string &what);
  /// A word or a throw naming @p what.
  std::string word(const std::string &what);

  const std::string &file() const { return _file; }
  SourceLine where(const FoamToken &token) const { return {_file, token.line}; }
  /// "file:line: message" at @p token.
  [[noreturn]] void fail(const FoamToken &token, const std::string &message) const;
  /// How a token reads in a message: 'word', "string", end of file.
  static std::string describe(const FoamToken &token);

private:
  FoamToken scan();

  std::string _text;
  std::string _file;
  std::size_t _pos = 0;
  int _line = 1;
  bool _hasPeeked = false;
  FoamToken _peeked;
};

} // namespace couplet::fluid::meshio
