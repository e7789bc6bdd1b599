#include "chain_kinematics.hpp"

#include <cmath>

namespace ikb::sim {

bool chain_kinematics_applies(const mjModel* m) {
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] != mjJNT_HINGE) return false;
  for (int b = 0; b < m->nbody; ++b)
    if (m->body_mocapid[b] >= 0) return false;
  return true;
}

namespace {

// Row-major 3 × 3 helpers: r = Av, C = AB, r = Aᵀv; c = a × b.
inline void mat_vec(double* r, const double* A, const double* v) {
  for (int i = 0; i < 3; ++i) r[i] = A[3 * i] * v[0] + A[3 * i + 1] * v[1] + A[3 * i + 2] * v[2];
}
inline void mat_t_vec(double* r, const double* A, const double* v) {
  for (int i = 0; i < 3; ++i) r[i] = A[i] * v[0] + A[3 + i] * v[1] + A[6 + i] * v[2];
}
inline void cross(double* c, const double* a, const double* b) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
inline void mat_mat(double* C, const double* A, const double* B) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

}  // namespace

ChainKinematics::ChainKinematics(const mjModel* m) {
  for (int i = 1; i < m->nbody; ++i) {
    Body b{m->body_parentid[i], m->body_jntadr[i], m->body_jntnum[i], {}, {}, true, {}, {}};
    for (int k = 0; k < 3; ++k) b.pos[k] = m->body_pos[3 * i + k];
    mju_quat2Mat(b.R, m->body_quat + 4 * i);
    for (int j = 0; j < 3 && b.permutation; ++j) {  // each column ±e_r, the rest within 1e-12 of 0
      int nonzero = 0;
      for (int r = 0; r < 3; ++r) {
        const double v = b.R[3 * r + j];
        if (std::abs(std::abs(v) - 1.0) <= 1e-12) {
          b.perm[j] = r;
          b.sign[j] = v > 0 ? 1.0 : -1.0;
          ++nonzero;
        } else if (!(std::abs(v) <= 1e-12)) {
          nonzero = 2;
        }
      }
      b.permutation = nonzero == 1;
    }
    bodies_.push_back(b);
    Inertial in{m->body_mass[i], {}, {}};
    double iR[9];  // principal axes in the body frame
    mju_quat2Mat(iR, m->body_iquat + 4 * i);
    for (int r = 0; r < 3; ++r) {
      in.pos[r] = m->body_ipos[3 * i + r];
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) in.I[3 * r + c] += iR[3 * r + k] * m->body_inertia[3 * i + k] * iR[3 * c + k];
    }
    inertials_.push_back(in);
  }
  velocity_.assign(6 * static_cast<std::size_t>(m->nbody), 0.0);
  for (int j = 0; j < m->njnt; ++j) {
    Joint jt{j, m->jnt_qposadr[j], m->jnt_dofadr[j], m->dof_armature[m->jnt_dofadr[j]], {}, {}, false, false};
    for (int k = 0; k < 3; ++k) {
      jt.axis[k] = m->jnt_axis[3 * j + k];
      jt.pos[k] = m->jnt_pos[3 * j + k];
    }
    jt.z_axis = jt.axis[0] == 0 && jt.axis[1] == 0 && jt.axis[2] == 1;
    jt.centred = jt.pos[0] == 0 && jt.pos[1] == 0 && jt.pos[2] == 0;
    joints_.push_back(jt);
  }
  for (int s = 0; s < m->nsite; ++s) {
    Site st{m->site_bodyid[s], {}, {}};
    for (int k = 0; k < 3; ++k) st.pos[k] = m->site_pos[3 * s + k];
    mju_quat2Mat(st.R, m->site_quat + 4 * s);
    sites_.push_back(st);
  }
}

void ChainKinematics::operator()(const mjModel* m, mjData* d) const {
  for (int k = 0; k < 3; ++k) d->xpos[k] = 0.0;
  for (int k = 0; k < 9; ++k) d->xmat[k] = k % 4 == 0 ? 1.0 : 0.0;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    const int i = static_cast<int>(b) + 1;
    // the frame in locals (the outputs are all double*: no aliasing in the arithmetic)
    double Rp[9], pp[3], xpos[3], R[9];
    for (int k = 0; k < 9; ++k) Rp[k] = d->xmat[9 * body.parent + k];
    for (int k = 0; k < 3; ++k) pp[k] = d->xpos[3 * body.parent + k];
    // the fixed offset and rotation relative to the parent
    mat_vec(xpos, Rp, body.pos);
    for (int k = 0; k < 3; ++k) xpos[k] += pp[k];
    if (body.permutation) {
      for (int r = 0; r < 3; ++r)
        for (int j = 0; j < 3; ++j) R[3 * r + j] = body.sign[j] * Rp[3 * r + body.perm[j]];
    } else {
      mat_mat(R, Rp, body.R);
    }
    for (int jj = 0; jj < body.joints; ++jj) {  // hinges (chain_kinematics_applies)
      const Joint& jt = joints_[static_cast<std::size_t>(body.first_joint + jj)];
      double axis[3], anchor[3];
      if (jt.z_axis) axis[0] = R[2], axis[1] = R[5], axis[2] = R[8];
      else mat_vec(axis, R, jt.axis);
      if (jt.centred) {
        for (int k = 0; k < 3; ++k) anchor[k] = xpos[k];
      } else {
        mat_vec(anchor, R, jt.pos);
        for (int k = 0; k < 3; ++k) anchor[k] += xpos[k];
      }
      for (int k = 0; k < 3; ++k) {
        d->xaxis[3 * jt.id + k] = axis[k];
        d->xanchor[3 * jt.id + k] = anchor[k];
      }
      // rotation by φ = θ − θ₀ about the axis: R ← R·Rot(a, φ)
      const double phi = d->qpos[jt.qadr] - m->qpos0[jt.qadr];
      const double s = std::sin(phi), c = std::cos(phi);
      if (jt.z_axis) {  // Rot(z, φ) turns columns 0 and 1
        for (int r = 0; r < 3; ++r) {
          const double u = R[3 * r], v = R[3 * r + 1];
          R[3 * r] = c * u + s * v;
          R[3 * r + 1] = c * v - s * u;
        }
      } else {  // Rodrigues: Rot = I + s[a]× + (1 − c)[a]×²
        const double* a = jt.axis;
        const double t = 1.0 - c;
        const double rot[9] = {c + t * a[0] * a[0],        t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1],
                               t * a[0] * a[1] + s * a[2], c + t * a[1] * a[1],        t * a[1] * a[2] - s * a[0],
                               t * a[0] * a[2] - s * a[1], t * a[1] * a[2] + s * a[0], c + t * a[2] * a[2]};
        double Rn[9];
        mat_mat(Rn, R, rot);
        for (int k = 0; k < 9; ++k) R[k] = Rn[k];
      }
      if (jt.centred) continue;  // xpos = anchor already
      double v[3];  // off-centre: the body origin moves about the anchor
      mat_vec(v, R, jt.pos);
      for (int k = 0; k < 3; ++k) xpos[k] = anchor[k] - v[k];
    }
    for (int k = 0; k < 3; ++k) d->xpos[3 * i + k] = xpos[k];
    for (int k = 0; k < 9; ++k) d->xmat[9 * i + k] = R[k];
  }
  for (const Site& st : sites_) {  // mj_local2Global of the sites
    const int s = static_cast<int>(&st - sites_.data());
    mat_vec(d->site_xpos + 3 * s, d->xmat + 9 * st.body, st.pos);
    for (int k = 0; k < 3; ++k) d->site_xpos[3 * s + k] += d->xpos[3 * st.body + k];
    mat_mat(d->site_xmat + 9 * s, d->xmat + 9 * st.body, st.R);
  }
}

double ChainKinematics::kinetic_energy(const mjData* d, const double* qvel) {
  double* __restrict vel = velocity_.data();  // body 0 (the world) stays at rest: zeros
  const double* __restrict xpos = d->xpos;
  const double* __restrict xmat = d->xmat;
  const double* __restrict xaxis = d->xaxis;
  const double* __restrict xanchor = d->xanchor;
  double twice = 0.0;  // 2·KE
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    const int i = static_cast<int>(b) + 1;
    const double* x = xpos + 3 * i;
    const double* wp = vel + 6 * body.parent;  // the parent's ω and origin velocity
    double w[3] = {wp[0], wp[1], wp[2]}, v[3], r[3], c[3];
    for (int k = 0; k < 3; ++k) r[k] = x[k] - xpos[3 * body.parent + k];
    cross(c, w, r);
    for (int k = 0; k < 3; ++k) v[k] = wp[3 + k] + c[k];
    for (int jj = 0; jj < body.joints; ++jj) {  // each hinge's twist θ̇ⱼ(aⱼ, aⱼ × (x − oⱼ))
      const Joint& jt = joints_[static_cast<std::size_t>(body.first_joint + jj)];
      const double qd = qvel[jt.dofadr];
      const double* a = xaxis + 3 * jt.id;
      for (int k = 0; k < 3; ++k) r[k] = x[k] - xanchor[3 * jt.id + k];
      cross(c, a, r);
      for (int k = 0; k < 3; ++k) {
        w[k] += qd * a[k];
        v[k] += qd * c[k];
      }
      twice += jt.armature * qd * qd;
    }
    for (int k = 0; k < 3; ++k) vel[6 * i + k] = w[k], vel[6 * i + 3 + k] = v[k];
    // in the body frame (ω_b = Rᵀω, v_b = Rᵀv): ‖v_c‖² = ‖v_b + ω_b × c‖², c the centre of mass,
    // and ω_bᵀ I_b ω_b with I_b the inertia about it (precomputed: iR diag(I) iRᵀ)
    const Inertial& in = inertials_[b];
    const double* R = xmat + 9 * i;
    double wb[3], vb[3];
    mat_t_vec(wb, R, w);
    mat_t_vec(vb, R, v);
    cross(c, wb, in.pos);
    for (int k = 0; k < 3; ++k) twice += in.mass * (vb[k] + c[k]) * (vb[k] + c[k]);
    const double* I = in.I;  // symmetric, row-major
    twice += wb[0] * (I[0] * wb[0] + 2.0 * (I[1] * wb[1] + I[2] * wb[2])) +
             wb[1] * (I[4] * wb[1] + 2.0 * I[5] * wb[2]) + wb[2] * I[8] * wb[2];
  }
  return 0.5 * twice;
}

}  // namespace ikb::sim
