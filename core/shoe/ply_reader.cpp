// PLY as Greg Turk's format describes it: a text header naming elements and their properties,
// then the data as text lines or packed binary in either byte order. Only the vertex positions
// and the faces' index lists are kept; every other property and element is read past.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "shoe/mesh_formats.hpp"
#include "util/number_text.hpp"

namespace capek::mesh_format {
namespace {

struct ParseError {
  int line;
  std::string message;
};

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalar_type(std::string_view s) {
  if (s == "char" || s == "int8") return Scalar::Int8;
  if (s == "uchar" || s == "uint8") return Scalar::UInt8;
  if (s == "short" || s == "int16") return Scalar::Int16;
  if (s == "ushort" || s == "uint16") return Scalar::UInt16;
  if (s == "int" || s == "int32") return Scalar::Int32;
  if (s == "uint" || s == "uint32") return Scalar::UInt32;
  if (s == "float" || s == "float32") return Scalar::Float32;
  if (s == "double" || s == "float64") return Scalar::Float64;
  return std::nullopt;
}

std::size_t size_of(Scalar t) {
  switch (t) {
    case Scalar::Int8:
    case Scalar::UInt8: return 1;
    case Scalar::Int16:
    case Scalar::UInt16: return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32: return 4;
    case Scalar::Float64: return 8;
  }
  return 1;
}

bool integral(Scalar t) {
  return t != Scalar::Float32 && t != Scalar::Float64;
}

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;
  bool list = false;
  Scalar count_type = Scalar::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  int line = 0;
};

enum class Encoding { None, Ascii, LittleEndian, BigEndian };

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::optional<double> parse_number(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

// Lines one at a time, numbered from 1, with the byte where the next one starts.
class Lines {
 public:
  explicit Lines(std::string_view bytes) : bytes_(bytes) {}
  std::optional<std::string_view> next() {
    if (pos_ >= bytes_.size()) return std::nullopt;
    std::size_t end = bytes_.find('\n', pos_);
    if (end == std::string_view::npos) end = bytes_.size();
    std::string_view l = bytes_.substr(pos_, end - pos_);
    pos_ = std::min(end + 1, bytes_.size());
    ++line_;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return l;
  }
  int line() const { return line_; }
  std::size_t pos() const { return pos_; }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

struct Header {
  Encoding encoding = Encoding::None;
  std::vector<Element> elements;
};

Header read_header(Lines& lines) {
  Header h;
  lines.next();  // "ply", checked by the caller
  for (;;) {
    const auto l = lines.next();
    if (!l) throw ParseError{0, "bad header: no end_header line"};
    const int at = lines.line();
    const auto t = split(*l);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") break;
    if (t[0] == "format") {
      if (t.size() != 3) throw ParseError{at, "bad header: expected 'format <encoding> 1.0'"};
      if (t[1] == "ascii")
        h.encoding = Encoding::Ascii;
      else if (t[1] == "binary_little_endian")
        h.encoding = Encoding::LittleEndian;
      else if (t[1] == "binary_big_endian")
        h.encoding = Encoding::BigEndian;
      else
        throw ParseError{at, "bad header: unknown format '" + std::string(t[1]) +
                                 "' (expected ascii, binary_little_endian or binary_big_endian)"};
    } else if (t[0] == "element") {
      if (t.size() != 3) throw ParseError{at, "bad header: expected 'element <name> <count>'"};
      Element e;
      e.name = std::string(t[1]);
      e.line = at;
      const auto [end, ec] = std::from_chars(t[2].data(), t[2].data() + t[2].size(), e.count);
      if (ec != std::errc() || end != t[2].data() + t[2].size())
        throw ParseError{
            at, "bad header: element " + e.name + "'s count '" + std::string(t[2]) + "' is not a whole number"};
      h.elements.push_back(std::move(e));
    } else if (t[0] == "property") {
      if (h.elements.empty()) throw ParseError{at, "bad header: a property before any element"};
      Property p;
      auto type = [&](std::string_view s) {
        const auto st = scalar_type(s);
        if (!st) throw ParseError{at, "bad header: unknown property type '" + std::string(s) + "'"};
        return *st;
      };
      if (t.size() == 5 && t[1] == "list") {
        p.list = true;
        p.count_type = type(t[2]);
        if (!integral(p.count_type))
          throw ParseError{at,
                           "bad header: a list's count type must be an integer type, got '" + std::string(t[2]) + "'"};
        p.type = type(t[3]);
        p.name = std::string(t[4]);
      } else if (t.size() == 3) {
        p.type = type(t[1]);
        p.name = std::string(t[2]);
      } else {
        throw ParseError{at,
                         "bad header: expected 'property <type> <name>' or 'property list <count type> <type> <name>'"};
      }
      h.elements.back().properties.push_back(std::move(p));
    } else {
      throw ParseError{at, "bad header: unexpected line '" + std::string(*l) + "'"};
    }
  }
  if (h.encoding == Encoding::None) throw ParseError{0, "bad header: no format line"};
  return h;
}

// The data after the header, one element instance at a time, as text lines or packed binary.
class Data {
 public:
  Data(std::string_view bytes, Lines lines, Encoding encoding) : bytes_(bytes), lines_(lines), encoding_(encoding) {
    pos_ = lines.pos();
  }

  void begin(const Element& e, std::uint64_t i) {
    element_ = &e;
    index_ = i;
    if (encoding_ != Encoding::Ascii) return;
    for (;;) {
      const auto l = lines_.next();
      if (!l)
        throw ParseError{0, "truncated data: the file ends after " + std::to_string(i) + " of " +
                                std::to_string(e.count) + " " + e.name + " lines"};
      tokens_ = split(*l);
      next_token_ = 0;
      if (!tokens_.empty()) return;
    }
  }

  void end() {
    if (encoding_ == Encoding::Ascii && next_token_ < tokens_.size())
      throw ParseError{line(), what() + " has more values than the header declares"};
  }

  double scalar(Scalar type, const std::string& property) {
    if (encoding_ == Encoding::Ascii) {
      if (next_token_ >= tokens_.size())
        throw ParseError{lines_.line(), what() + " has no value for '" + property + "' (the line ends)"};
      const std::string_view t = tokens_[next_token_++];
      const auto v = parse_number(t);
      if (!v) throw ParseError{lines_.line(), what() + ": '" + std::string(t) + "' is not a number (" + property + ")"};
      if (integral(type) && std::isfinite(*v) && *v != std::floor(*v))
        throw ParseError{lines_.line(), what() + ": '" + std::string(t) + "' is not a whole number (" + property + ")"};
      return *v;
    }
    const std::size_t n = size_of(type);
    if (pos_ + n > bytes_.size())
      throw ParseError{0, "truncated data: the file ends inside " + what() + " of " + std::to_string(element_->count) +
                              " (" + std::to_string(bytes_.size()) + " bytes)"};
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + pos_, n);
    pos_ += n;
    const bool file_little = encoding_ == Encoding::LittleEndian;
    if (file_little != (std::endian::native == std::endian::little))
      for (std::size_t k = 0; k < n / 2; ++k) std::swap(raw[k], raw[n - 1 - k]);
    return decode(type, raw);
  }

  // A list's length, checked to fit in what is left of the file before anything is read.
  std::uint64_t count(Scalar count_type, Scalar item_type, const std::string& property) {
    const double c = scalar(count_type, property + "'s count");
    if (!(c >= 0) || c > 4294967295.0)
      throw ParseError{line(), what() + " has a list count of " + number_text(c) + " for '" + property + "'"};
    const auto n = static_cast<std::uint64_t>(c);
    if (encoding_ != Encoding::Ascii && n * size_of(item_type) > bytes_.size() - pos_)
      throw ParseError{0, "truncated data: the file ends inside " + what() + " of " + std::to_string(element_->count) +
                              " (its " + property + " lists " + std::to_string(n) + " entries)"};
    return n;
  }

  int line() const { return encoding_ == Encoding::Ascii ? lines_.line() : 0; }
  std::string what() const { return element_->name + " " + std::to_string(index_); }

 private:
  static double decode(Scalar type, const unsigned char* raw) {
    auto as = [raw](auto v) {
      std::memcpy(&v, raw, sizeof v);
      return static_cast<double>(v);
    };
    switch (type) {
      case Scalar::Int8: return as(std::int8_t{});
      case Scalar::UInt8: return as(std::uint8_t{});
      case Scalar::Int16: return as(std::int16_t{});
      case Scalar::UInt16: return as(std::uint16_t{});
      case Scalar::Int32: return as(std::int32_t{});
      case Scalar::UInt32: return as(std::uint32_t{});
      case Scalar::Float32: return as(float{});
      case Scalar::Float64: return as(double{});
    }
    return 0;
  }

  std::string_view bytes_;
  Lines lines_;
  Encoding encoding_;
  std::size_t pos_ = 0;
  std::vector<std::string_view> tokens_;
  std::size_t next_token_ = 0;
  const Element* element_ = nullptr;
  std::uint64_t index_ = 0;
};

int find_property(const Element& e, std::string_view name) {
  for (std::size_t k = 0; k < e.properties.size(); ++k)
    if (e.properties[k].name == name) return static_cast<int>(k);
  return -1;
}

TriangleMesh read(std::string_view bytes) {
  Lines lines(bytes);
  const Header h = read_header(lines);

  const Element* vertex = nullptr;
  const Element* face = nullptr;
  for (const auto& e : h.elements) {
    if (e.name == "vertex" && !vertex) vertex = &e;
    if (e.name == "face" && !face) face = &e;
  }
  if (!vertex) throw ParseError{0, "bad header: no vertex element"};
  std::array<int, 3> xyz{};
  for (int k = 0; k < 3; ++k) {
    const char* name = k == 0 ? "x" : k == 1 ? "y" : "z";
    xyz[k] = find_property(*vertex, name);
    if (xyz[k] < 0 || vertex->properties[xyz[k]].list)
      throw ParseError{vertex->line,
                       std::string("bad header: the vertex element has no scalar property '") + name + "'"};
  }
  // Indices are ints in TriangleMesh.
  if (vertex->count > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    throw ParseError{vertex->line, "more vertices than this program can index"};
  if (!face) throw ParseError{0, "no triangles: there is no face element (a point cloud is not a surface)"};
  int indices = find_property(*face, "vertex_indices");
  if (indices < 0) indices = find_property(*face, "vertex_index");
  if (indices < 0 || !face->properties[indices].list)
    throw ParseError{face->line, "bad header: the face element has no list property vertex_indices (or vertex_index)"};

  TriangleMesh mesh;
  Data data(bytes, lines, h.encoding);
  std::vector<double> polygon;
  for (const auto& e : h.elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      data.begin(e, i);
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& prop = e.properties[k];
        if (!prop.list) {
          const double v = data.scalar(prop.type, prop.name);
          if (&e == vertex)
            for (int c = 0; c < 3; ++c)
              if (xyz[c] == static_cast<int>(k)) p[c] = v;
          continue;
        }
        const std::uint64_t n = data.count(prop.count_type, prop.type, prop.name);
        const bool keep = &e == face && static_cast<int>(k) == indices;
        polygon.clear();
        for (std::uint64_t j = 0; j < n; ++j) {
          const double v = data.scalar(prop.type, prop.name);
          if (keep) polygon.push_back(v);
        }
        if (!keep) continue;
        if (n < 3)
          throw ParseError{data.line(),
                           data.what() + " has " + std::to_string(n) + " vertices: a face needs at least 3"};
        for (const double v : polygon) {
          if (!(v >= 0 && v < static_cast<double>(vertex->count)) || v != std::floor(v))
            throw ParseError{data.line(), data.what() + " has index " + number_text(v) + " but there are " +
                                              std::to_string(vertex->count) + " vertices"};
        }
        // A polygon as a fan from its first corner (scans' polygons are small and convex).
        for (std::size_t j = 1; j + 1 < polygon.size(); ++j)
          mesh.triangles.push_back(
              {static_cast<int>(polygon[0]), static_cast<int>(polygon[j]), static_cast<int>(polygon[j + 1])});
      }
      data.end();
      if (&e == vertex) {
        if (!p.allFinite())
          throw ParseError{data.line(), data.what() + " has a non-finite coordinate (" + number_text(p.x()) + ", " +
                                            number_text(p.y()) + ", " + number_text(p.z()) + ")"};
        mesh.vertices.push_back(p);
      }
    }
  }
  if (mesh.triangles.empty()) throw ParseError{face->line, "no triangles: the face element is empty"};
  return mesh;
}

}  // namespace

std::optional<TriangleMesh> read_ply(std::string_view bytes, const std::string& label, std::string* error) {
  try {
    return read(bytes);
  } catch (const ParseError& e) {
    if (error) *error = located(label, e.line, e.message);
    return std::nullopt;
  }
}

}  // namespace capek::mesh_format
