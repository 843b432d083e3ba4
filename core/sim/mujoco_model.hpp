#pragma once
#include <memory>
#include <string>

struct mjModel_;
struct mjData_;

namespace capek {

// Owns a compiled MuJoCo model and one data block for it.
class MujocoModel {
 public:
  // Compiles MJCF text in memory (through MuJoCo's virtual file system); nothing on failure,
  // with MuJoCo's message in `error`.
  static std::unique_ptr<MujocoModel> from_xml(const std::string& xml, std::string* error);
  ~MujocoModel();
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  mjModel_* m() const { return m_; }
  mjData_* d() const { return d_; }
  int body(const char* name) const;  // −1 when absent
  int geom(const char* name) const;
  int site(const char* name) const;

 private:
  MujocoModel(mjModel_* m, mjData_* d) : m_(m), d_(d) {}
  mjModel_* m_;
  mjData_* d_;
};

}  // namespace capek
