#include "toml_document.hpp"

#include <cstdlib>

#include "fieldguide/core/error.hpp"

namespace fieldguide::app {

namespace {

// A private-use code point beyond the BMP: the whitespace test returns
// `false` for it before reaching its lookup table.
constexpr char32_t kPlaceholder = 0x10FFFD;
constexpr std::string_view kPlaceholderUtf8 = "\xF4\x8F\xBF\xBD";

// The non-ASCII code points toml++ 3.3 takes for whitespace; they reach no
// undefined branch and keep their meaning.
bool toml_whitespace(char32_t c) {
  return c == 0x85 || c == 0xA0 || c == 0x1680 || c == 0x180E || (c >= 0x2000 && c <= 0x200B) ||
         c == 0x2028 || c == 0x2029 || c == 0x202F || c == 0x205F || c == 0x2060 || c == 0x3000 ||
         c == 0xFEFF;
}

// Strict UTF-8 (no overlong forms, surrogates or values past U+10FFFF, as
// toml++ demands): the length of the sequence at `i`, or 0 if invalid.
std::size_t decode(std::string_view s, std::size_t i, char32_t& c) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b = byte(i);
  const std::size_t n = b > 0xF4 ? 0 : b >= 0xF0 ? 4 : b >= 0xE0 ? 3 : b >= 0xC0 ? 2 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  c = b & (0x7F >> n);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    c = (c << 6) | (byte(i + k) & 0x3F);
  }
  const char32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
  if (c < least[n] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return 0;
  return n;
}

bool before(const toml::source_position& a, const toml::source_position& b) {
  return a.line < b.line || (a.line == b.line && a.column < b.column);
}

}  // namespace

TomlDocument::TomlDocument(const std::string& text, std::string path) : path_(std::move(path)) {
  std::string masked;
  masked.reserve(text.size());
  std::size_t i = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) masked += text.substr(0, 3), i = 3;  // not counted
  toml::source_position at{1, 0};
  while (i < text.size()) {
    const unsigned char b = static_cast<unsigned char>(text[i]);
    char32_t c = 0;
    const std::size_t n = b < 0x80 ? 1 : decode(text, i, c);
    if (b == '\n') {
      ++at.line, at.column = 0, masked += '\n', ++i;
      continue;
    }
    ++at.column;
    if (n <= 1) {  // ASCII, or a byte toml++ refuses as invalid UTF-8
      masked += text[i++];
      continue;
    }
    if ((c <= 0xFFFF && !toml_whitespace(c)) || c == kPlaceholder) {
      substitutions_.push_back({{at.line, at.column}, text.substr(i, n)});
      masked += kPlaceholderUtf8;
    } else {
      masked.append(text, i, n);
    }
    i += n;
  }
  try {
    root_ = toml::parse(masked, std::string_view(path_));
  } catch (const toml::parse_error& e) {
    // Put the character back into the message: the one on the error's line
    // nearest to its column.
    const toml::source_position p = e.source().begin;
    const Substitution* near = nullptr;
    for (const Substitution& s : substitutions_)
      if (s.at.line == p.line &&
          (!near || std::abs(static_cast<long>(s.at.column) - static_cast<long>(p.column)) <
                        std::abs(static_cast<long>(near->at.column) - static_cast<long>(p.column))))
        near = &s;
    std::string what(e.description());
    // Search on after each replacement: the original may be the placeholder
    // itself (the input held U+10FFFD), and searching from the start again
    // would replace it forever.
    const std::string original = near ? near->original : "?";
    for (std::size_t k = 0; (k = what.find(kPlaceholderUtf8, k)) != std::string::npos;
         k += original.size())
      what.replace(k, kPlaceholderUtf8.size(), original);
    throw Error(where(e.source()) + ": TOML syntax error: " + what,
                near ? "non-ASCII text belongs inside quotes or after '#'" : "");
  }
  restore_strings(root_);
}

std::string TomlDocument::where(const toml::source_region& r) const {
  return path_ + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

std::string TomlDocument::key_text(const toml::key& k) const {
  return restored(k.str(), k.source()).value_or(std::string(k.str()));
}

// The placeholders of `masked`, read from region `r`, replaced in order by
// the characters substituted inside `r`. A placeholder written as an escape
// (\U0010FFFD) makes the counts differ: then nothing is returned.
std::optional<std::string> TomlDocument::restored(std::string_view masked,
                                                  const toml::source_region& r) const {
  if (masked.find(kPlaceholderUtf8) == std::string_view::npos) return std::string(masked);
  std::vector<const Substitution*> inside;
  for (const Substitution& s : substitutions_)
    if (!before(s.at, r.begin) && before(s.at, r.end)) inside.push_back(&s);
  std::string out;
  std::size_t used = 0, from = 0;
  for (std::size_t k; (k = masked.find(kPlaceholderUtf8, from)) != std::string_view::npos;) {
    if (used == inside.size()) return std::nullopt;
    out.append(masked, from, k - from);
    out += inside[used++]->original;
    from = k + kPlaceholderUtf8.size();
  }
  if (used != inside.size()) return std::nullopt;
  out.append(masked, from);
  return out;
}

void TomlDocument::restore_strings(toml::node& n) {
  if (toml::table* t = n.as_table()) {
    for (auto&& [k, v] : *t) restore_strings(v);
  } else if (toml::array* a = n.as_array()) {
    for (toml::node& v : *a) restore_strings(v);
  } else if (toml::value<std::string>* s = n.as_string()) {
    if (s->get().find(kPlaceholderUtf8) == std::string::npos) return;
    std::optional<std::string> original = restored(s->get(), s->source());
    if (!original)
      throw Error(where(s->source()) + ": the string holds U+10FFFD as an escape",
                  "this reader reserves that code point; write the text without it");
    s->get() = std::move(*original);
  }
}

}  // namespace fieldguide::app
