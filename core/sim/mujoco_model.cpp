#include "sim/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <cstring>

namespace capek {

std::unique_ptr<MujocoModel> MujocoModel::from_xml(const std::string& xml, std::string* error) {
  // mjVFS is about 2 MB: on the heap, never on the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "cell.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size() + 1)) != 0) {
    if (error) *error = "MuJoCo: cannot allocate the virtual file";
    return nullptr;
  }
  const int id = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[id], xml.c_str(), xml.size() + 1);
  char message[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), message, sizeof message);
  mj_deleteVFS(vfs.get());
  if (!m) {
    if (error) *error = std::string("MuJoCo: ") + message;
    return nullptr;
  }
  mjData* d = mj_makeData(m);
  if (!d) {
    mj_deleteModel(m);
    if (error) *error = "MuJoCo: cannot allocate the model's data";
    return nullptr;
  }
  return std::unique_ptr<MujocoModel>(new MujocoModel(m, d));
}

MujocoModel::~MujocoModel() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

int MujocoModel::body(const char* name) const {
  return mj_name2id(m_, mjOBJ_BODY, name);
}
int MujocoModel::geom(const char* name) const {
  return mj_name2id(m_, mjOBJ_GEOM, name);
}
int MujocoModel::site(const char* name) const {
  return mj_name2id(m_, mjOBJ_SITE, name);
}

}  // namespace capek
