#include "config/io_box.hpp"

#include <stdexcept>

#include "capek/resources/embedded.hpp"
#include "config/yaml_reader.hpp"

namespace capek {
namespace {

bool parse_role(const std::string& s, IoRole& role) {
  static const std::pair<const char*, IoRole> kRoles[] = {{"none", IoRole::None},
                                                          {"estop_external_a", IoRole::EStopExternalA},
                                                          {"estop_external_b", IoRole::EStopExternalB},
                                                          {"estop_partner", IoRole::EStopPartner},
                                                          {"brush_output", IoRole::BrushOutput}};
  for (const auto& [name, r] : kRoles)
    if (s == name) {
      role = r;
      return true;
    }
  return false;
}

}  // namespace

std::vector<int> IoBox::indexes_of(IoRole role) const {
  std::vector<int> out;
  for (int i = 0; i < kIoSignals; ++i)
    if (signals[i].role == role) out.push_back(i);
  return out;
}

Loaded<IoBox> load_io_box_yaml_text(std::string_view text, const std::string& label) {
  YamlReader r(label);
  Loaded<IoBox> out;
  const auto root = r.parse(text);
  if (root && r.expect_map(*root, "", {"io_box"})) {
    const YAML::Node box = (*root)["io_box"];
    IoBox io;
    if (box && r.expect_map(box, "io_box", {"signals"})) {
      const YAML::Node list = box["signals"];
      if (list && r.expect_sequence(list, "io_box.signals", kIoSignals)) {
        for (int i = 0; i < kIoSignals; ++i) {
          const std::string path = YamlReader::index("io_box.signals", static_cast<std::size_t>(i));
          const YAML::Node n = list[i];
          if (!r.expect_map(n, path, {"number", "name", "role"}, {"normally_closed"})) continue;
          IoSignal& s = io.signals[i];
          const double number = r.number(n, "number", path).value_or(0);
          if (number != i + 1)
            r.error(n["number"], YamlReader::join(path, "number"),
                    Phrase(CAPEK_PHRASE("yaml", "must be %1 (signals in order)"), {std::to_string(i + 1)}));
          s.number = i + 1;
          s.name = r.string(n, "name", path).value_or("");
          const std::string role = r.string(n, "role", path).value_or("none");
          if (!parse_role(role, s.role))
            r.error(
                n["role"], YamlReader::join(path, "role"),
                Phrase(CAPEK_PHRASE("yaml", "unknown role '%1' (none, estop_external_a, estop_external_b, estop_partner, brush_output)"),
                       {role}));
          if (const YAML::Node nc = n["normally_closed"]; nc && !YAML::convert<bool>::decode(nc, s.normally_closed))
            r.error(nc, YamlReader::join(path, "normally_closed"), Phrase(CAPEK_PHRASE("yaml", "expected true or false")));
        }
      }
    }
    if (!r.failed()) out.value = io;
  }
  out.errors = r.errors();
  return out;
}

const IoBox& IoBox::builtin() {
  static const IoBox box = [] {
    auto loaded = load_io_box_yaml_text(resources::builtin_io_box_yaml(), "<built-in resources/io/io-box.yaml>");
    if (!loaded.ok()) throw std::logic_error("built-in I/O box invalid:\n" + loaded.error_text());
    return *loaded.value;
  }();
  return box;
}

}  // namespace capek
