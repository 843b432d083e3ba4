#include "util/phrase.hpp"

#include <cstdio>

namespace capek {

std::string to_string(const Phrase::Arg& a) {
  switch (a.kind()) {
    case Phrase::Arg::Kind::Text: return a.text();
    case Phrase::Arg::Kind::Phrase: return to_string(a.phrase());
    case Phrase::Arg::Kind::Number: {
      char b[64];
      std::snprintf(b, sizeof b, a.format() == 'f' ? "%.*f" : "%.*g", a.precision(), a.value());
      return b;
    }
  }
  return {};
}

std::string fill_pattern(const std::string& pattern, const std::vector<std::string>& args) {
  std::string out;
  out.reserve(pattern.size());
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] == '%' && i + 1 < pattern.size()) {
      const std::size_t n = static_cast<std::size_t>(pattern[i + 1] - '0');
      if (pattern[i + 1] >= '1' && pattern[i + 1] <= '9' && n <= args.size()) {
        out += args[n - 1];
        ++i;
        continue;
      }
    }
    out += pattern[i];
  }
  return out;
}

std::string to_string(const Phrase& p) {
  if (p.verbatim()) return p.verbatim_text();
  std::vector<std::string> args;
  for (const auto& a : p.args()) args.push_back(to_string(a));
  return fill_pattern(p.pattern(), args);
}

Phrase listed(const std::vector<Phrase>& parts, char separator) {
  if (parts.empty()) return {};
  Phrase all = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i)
    all = separator == ','
              ? Phrase(CAPEK_PHRASE("list", "%1, %2"), {all, parts[i]})
              : Phrase(CAPEK_PHRASE("list", "%1; %2"), {all, parts[i]});
  return all;
}

}  // namespace capek
