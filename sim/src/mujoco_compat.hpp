#pragma once
// The MuJoCo calls whose signatures changed between versions, in one place. Debian 12 ships
// MuJoCo 2.2.2: mj_fullM(m, dst, M) with M the sparse inertia in d->qM. (From 3.x on the
// signature and the sparse layout changed; adapt here only.)
#include <mujoco/mujoco.h>

namespace ikb::compat {

// Dense nv × nv row-major joint-space inertia from the current d->qM.
inline void full_inertia(const mjModel* m, const mjData* d, mjtNum* dst) {
  mj_fullM(m, dst, d->qM);
}

}  // namespace ikb::compat
