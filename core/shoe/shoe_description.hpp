#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.hpp"
#include "model/types.hpp"
#include "shoe/shoe_shape.hpp"

namespace capek {

// A shoe as a cleaning plans for it (resources/shoes/builtin.yaml): either primitives, which the
// simulated cell builds and whose tessellation the plan uses, or a scanned mesh.
struct ShoeDescription {
  std::string name;
  Pose pose = Pose::Identity();           // the shoe frame (sole's centre) in the robot base frame
  std::vector<ShoePrimitive> primitives;  // empty for a mesh shoe
  TriangleMesh mesh;                      // tessellated or loaded, in the shoe frame, regions assigned
  std::string source;                     // the YAML file, or "built-in"
  std::string mesh_file;                  // the scan's path as opened; empty for primitives
};

// Validates a whole shoe file; every error with file:line:column and key path. A mesh file is
// looked for relative to `base_dir` (the YAML's folder) unless its path is absolute.
Loaded<ShoeDescription> load_shoe_yaml_text(std::string_view text, const std::string& label,
                                            const std::string& base_dir);
Loaded<ShoeDescription> load_shoe_yaml_file(const std::string& path);

// The compiled-in resources/shoes/builtin.yaml (its primitives are builtin_shoe_primitives()).
const ShoeDescription& builtin_shoe();

}  // namespace capek
