#pragma once
#include <concepts>
#include <memory>
#include <string>
#include <vector>

// lupdate reads CAPEK_PHRASE as QT_TRANSLATE_NOOP (translations/README.md), so a pattern written
// with it is in the console's translation catalogue under its context; here it is the two
// arguments of Phrase's constructor, nothing more.
#define CAPEK_PHRASE(context, pattern) context, pattern

namespace capek {

// A sentence the core reports to a person, as data (issue 16): an English pattern with %1…%9 and
// its arguments, the pattern marked with CAPEK_PHRASE. to_string() fills it in English for the
// command line, the files and the logs; the console looks the pattern up in its catalogue
// (Texts::phrase) and fills the translation with the same arguments, numbers in the operator's
// format. This is the long tail of error details (a refused move, a settings problem, a plan's
// reason): each keeps its figures without an enumeration of its own.
//
// A Phrase made from a std::string is verbatim: a text the core cannot word (a path, a library's
// message), shown as it is in every language.
class Phrase {
 public:
  // One %N: a text (shown as is), a number (formatted like printf's %.*g or %.*f in English, in the
  // locale's format in the console), or a phrase of its own (translated too).
  class Arg {
   public:
    enum class Kind { Text, Number, Phrase };
    Arg(std::string text) : kind_(Kind::Text), text_(std::move(text)) {}
    Arg(const char* text) : kind_(Kind::Text), text_(text) {}
    // A count or an index: a whole number, no exponent. (An identifier such as a port or a line
    // number is a text: the console would group its digits.)
    template <std::integral I>
    Arg(I count) : kind_(Kind::Number), value_(static_cast<double>(count)), format_('f'), precision_(0) {}
    // A measured figure says how it is written: g() or f().
    Arg(double) = delete;
    Arg(const Phrase& phrase) : kind_(Kind::Phrase), phrase_(std::make_shared<Phrase>(phrase)) {}
    // printf's %.*g: `precision` significant digits, trailing zeros dropped.
    static Arg g(double value, int precision = 6) { return Arg(value, 'g', precision); }
    // printf's %.*f: `decimals` after the point.
    static Arg f(double value, int decimals) { return Arg(value, 'f', decimals); }

    Kind kind() const { return kind_; }
    const std::string& text() const { return text_; }
    double value() const { return value_; }
    char format() const { return format_; }
    int precision() const { return precision_; }
    const Phrase& phrase() const { return *phrase_; }

   private:
    Arg(double v, char format, int precision)
        : kind_(Kind::Number), value_(v), format_(format), precision_(precision) {}
    Kind kind_;
    std::string text_;
    double value_ = 0;
    char format_ = 'g';
    int precision_ = 6;
    std::shared_ptr<const Phrase> phrase_;
  };

  Phrase() = default;
  Phrase(std::string verbatim) : verbatim_(std::move(verbatim)) {}
  Phrase(const char* verbatim) : verbatim_(verbatim) {}
  // Phrase(CAPEK_PHRASE("loop", "step: A%1 beyond its joint limit"), {joint})
  Phrase(const char* context, const char* pattern, std::vector<Arg> args = {})
      : context_(context), pattern_(pattern), args_(std::move(args)) {}

  bool empty() const { return pattern_ == nullptr && verbatim_.empty(); }
  bool verbatim() const { return pattern_ == nullptr; }
  const std::string& verbatim_text() const { return verbatim_; }
  const char* context() const { return context_; }
  const char* pattern() const { return pattern_; }
  const std::vector<Arg>& args() const { return args_; }

 private:
  std::string verbatim_;
  const char* context_ = nullptr;
  const char* pattern_ = nullptr;
  std::vector<Arg> args_;
};

// In English: the pattern filled with its arguments.
std::string to_string(const Phrase& p);
std::string to_string(const Phrase::Arg& a);

// The parts in order, "a; b; c" (';') or "a, b, c" (','): each part translated in the console. An
// empty list is an empty phrase.
Phrase listed(const std::vector<Phrase>& parts, char separator = ';');

// Fills %1…%9 of `pattern` with `args` in one pass, so an argument's own "%2" stays as it is; a %N
// without an argument stays as written. The console fills its translations with it too.
std::string fill_pattern(const std::string& pattern, const std::vector<std::string>& args);

}  // namespace capek
