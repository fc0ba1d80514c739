// Internal: TOML text parsed by toml++ without feeding it the code points its
// 3.3 release (Debian 12) cannot classify.
//
// Its whitespace test reaches __builtin_unreachable for many BMP code points
// (U+00A1..U+0499 and U+2C6E..U+3067 among them: Greek letters, accented
// Latin) wherever the parser asks "is this whitespace?": outside strings, in
// bare values, and after a line-ending backslash in a multi-line string. A
// lexer of our own that guesses where strings are cannot agree with toml++ on
// every malformed file (the fuzzer found `k = 4x="θ`, where toml++ reads the
// quote as part of a bare value). So the parser decides the structure itself:
// every non-ASCII BMP code point that TOML does not treat as whitespace is
// replaced by one placeholder of the same lexical class (non-ASCII, not
// whitespace, not a bare-key character; the whitespace test returns early for
// it), toml++ parses that, and the original characters are put back into the
// strings, keys and messages by source position (toml++ counts columns in
// code points, so the positions agree).
//
// Its parser also states internal checks that input can break: "a table
// header starts with a key character" is false for `[!]`. Without NDEBUG the
// check is an assert (a Debug build aborts); with NDEBUG it becomes an
// optimizer assumption (__builtin_assume under clang: undefined behaviour).
// Both are no-ops here, as in a GCC Release build, and the parser reports
// the syntax error it meets next.
#pragma once

#ifndef TOML_ASSERT
#define TOML_ASSERT(expr) static_cast<void>(0)
#endif
#include <toml++/impl/preprocessor.h>  // defines TOML_ASSERT_ASSUME; toml.h does not again
#undef TOML_ASSERT_ASSUME
#define TOML_ASSERT_ASSUME(expr) static_cast<void>(0)
#include <toml++/toml.h>

#include <optional>
#include <string>
#include <vector>

namespace fieldguide::app {

class TomlDocument {
 public:
  /// Parses `text`; `path` names it in messages. Throws Error naming the
  /// file, line and column of a syntax error.
  TomlDocument(const std::string& text, std::string path);

  const toml::table& root() const { return root_; }

  /// "path:line:column" of a region's start.
  std::string where(const toml::source_region& r) const;

  /// The key as the file spells it.
  std::string key_text(const toml::key& k) const;

 private:
  struct Substitution {
    toml::source_position at;
    std::string original;  // its UTF-8 bytes
  };
  std::optional<std::string> restored(std::string_view masked, const toml::source_region& r) const;
  void restore_strings(toml::node& n);

  std::string path_;
  std::vector<Substitution> substitutions_;  // in text order
  toml::table root_;
};

}  // namespace fieldguide::app
