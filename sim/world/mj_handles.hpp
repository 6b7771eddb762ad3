// RAII owners for MuJoCo's C handles (model, data, virtual file system).
#pragma once

#include <memory>

#include <mujoco/mujoco.h>

namespace gf::sim {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
/// mjVFS is a ~2 MB struct: heap-allocated, files freed before the struct.
struct MjVfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

using ModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using DataPtr = std::unique_ptr<mjData, MjDataDeleter>;
using VfsPtr = std::unique_ptr<mjVFS, MjVfsDeleter>;

inline VfsPtr makeVfs() {
  VfsPtr v(new mjVFS);
  mj_defaultVFS(v.get());
  return v;
}

}  // namespace gf::sim
