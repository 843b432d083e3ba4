#include "calibration/calibration_report.hpp"

#include <cmath>
#include <cstdio>

#include "calibration/payload_identification.hpp"

namespace capek {
namespace {

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
// One snprintf for the whole vector (GCC 12's -Wrestrict misfires on "[" + std::string chains).
std::string vec3(const Eigen::Vector3d& v, double scale = 1, const char* f = "%.4f") {
  const std::string pattern = std::string("[") + f + ", " + f + ", " + f + "]";
  char buf[128];
  std::snprintf(buf, sizeof buf, pattern.c_str(), scale * v.x(), scale * v.y(), scale * v.z());
  return buf;
}

std::string tool_lines(const ToolDescription& t) {
  std::string s;
  for (const auto& p : t.parts)
    s += "| " + p.name + " | " + fmt("%.4f", p.mass_kg) + " | " + vec3(p.com_m, 1e3, "%.1f") + " |\n";
  return s;
}

}  // namespace

std::string calibration_report_md(const std::string& name, const CalibrationRunResult& r, const CalibrationRunSettings& s,
                      const ToolDescription* result_tool, const ToolDescription* current, const std::string& link,
                      const std::string& out) {
  std::string md = "# Tool calibration: " + name + "\n\n";
  md += "Link: " + link + ". Poses: " + std::to_string(r.poses.size()) + ", brush " +
        (s.brush_off && s.brush_on ? "off and on"
         : s.brush_on              ? "on"
                                   : "off") +
        (s.no_tool ? ", no tool (baseline run)" : "") +
        (s.baseline ? ", baseline subtracted" : ", no baseline (the arm's model error stays in the result)") + ".\n\n";
  if (!r.completed) {
    md += "**Not completed:** " + r.error + "\n";
    return md;
  }
  md += "**Completed.** Written: `" + out + "`.\n\n";
  const PayloadEstimate& e = r.estimate;
  md += "## Estimate\n\n";
  md += "- mass: " + fmt("%.4f", e.mass_kg) + " kg\n";
  md += "- centre of mass (flange frame): " + vec3(e.com_m, 1e3, "%.1f") + " mm\n";
  md += "- wrench offset (flange frame): f " + vec3(e.offset.head<3>(), 1, "%.3f") + " N, m " +
        vec3(e.offset.tail<3>(), 1, "%.4f") + " N·m\n";
  md += "- condition number: " + fmt("%.2f", e.condition) + " (refused above " + fmt("%.0f", kMaxPayloadCondition) +
        ")\n";
  md += "- recordings repeated after a disturbance: " + std::to_string(r.repeats) + "\n";
  if (r.brush_on_offset)
    md += "- brush-on shift (flange frame): f " + vec3(r.brush_on_offset->head<3>(), 1, "%.3f") + " N, m " +
          vec3(r.brush_on_offset->tail<3>(), 1, "%.4f") + " N·m\n";
  md += "\n## Residuals per pose (after the fit)\n\n| pose | force [N] | moment [N·m] |\n|---|---|---|\n";
  for (std::size_t i = 0; i < e.residual_force_n.size(); ++i)
    md += "| " + std::to_string(i + 1) + " | " + fmt("%.3f", e.residual_force_n[i]) + " | " +
          fmt("%.4f", i < e.residual_moment_nm.size() ? e.residual_moment_nm[i] : NAN) + " |\n";
  if (result_tool) {
    md += "\n## Tool file\n\n| part | mass [kg] | centre of mass [mm] |\n|---|---|---|\n" + tool_lines(*result_tool);
    md +=
        "| total | " + fmt("%.4f", result_tool->total_mass()) + " | " + vec3(result_tool->com(), 1e3, "%.1f") + " |\n";
    if (current) {
      md += "\n## The current tool file (" + current->name +
            ")\n\n| part | mass [kg] | centre of mass [mm] |\n|---|---|---|\n" + tool_lines(*current);
      md += "| total | " + fmt("%.4f", current->total_mass()) + " | " + vec3(current->com(), 1e3, "%.1f") + " |\n";
      md += "\nbrush-on offset f " + vec3(current->brush_on_offset.head<3>(), 1, "%.3f") + " N; total mass change " +
            fmt("%+.4f", result_tool->total_mass() - current->total_mass()) + " kg.\n";
    }
  }
  return md;
}


}  // namespace capek
