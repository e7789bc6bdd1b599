// qp-exact's subproblem factorisations (qp_kkt.hpp): plain loops over fixed-capacity arrays.
#include "qp_kkt.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace ikb::qp {
namespace {

constexpr std::uint64_t kSign = std::uint64_t{1} << 63;

// The helpers take the size as K > 0 at compile time (unrolled loops) or k at run time (K = 0).
// In-place factorisation of the leading k × k block of A (lower triangle read and written):
// Cholesky A = LLᵀ, or (kLdlt) LDLᵀ with unit L below the diagonal and D on it, which has the
// same pivots without Cholesky's square roots (their latency, and a division's, is most of a
// 6 × 6 factorisation). inv[j] = 1/L_jj or 1/d_j (the solves multiply). False when a pivot is
// ≤ tol.
template <int K, bool kLdlt, class M>
bool factorise(M& A, int k_, double tol, double* inv) {
  const int k = K > 0 ? K : std::min(k_, static_cast<int>(std::extent_v<std::remove_cvref_t<M>>));
  #pragma GCC unroll 12
  for (int j = 0; j < k; ++j) {
    double w[std::extent_v<std::remove_cvref_t<M>>];  // w_l = L_jl (Cholesky) or L_jl d_l
    double d = A[j][j];
    #pragma GCC unroll 12
    for (int l = 0; l < j; ++l) {
      w[l] = kLdlt ? A[j][l] * A[l][l] : A[j][l];
      d -= A[j][l] * w[l];
    }
    if (!(d > tol)) return false;
    if (!kLdlt) d = std::sqrt(d);
    A[j][j] = d;
    const double r = inv[j] = 1.0 / d;
    #pragma GCC unroll 12
    for (int i = j + 1; i < k; ++i) {
      double s = A[i][j];
      #pragma GCC unroll 12
      for (int l = 0; l < j; ++l) s -= A[i][l] * w[l];
      A[i][j] = s * r;
    }
  }
  return true;
}
template <int K, class M>
bool cholesky(M& A, int k, double tol, double* inv) { return factorise<K, false>(A, k, tol, inv); }
template <int K, class M>
bool ldlt(M& A, int k, double tol, double* inv) { return factorise<K, true>(A, k, tol, inv); }

// b ← L⁻¹b and b ← L⁻ᵀb for the leading k × k lower triangle L, inv = its reciprocal diagonal
// (nullptr: L has a unit diagonal, LDLᵀ's).
template <int K, class M>
void lower_solve(const M& L, const double* inv, int k_, double* b) {
  const int k = K > 0 ? K : std::min(k_, static_cast<int>(std::extent_v<std::remove_cvref_t<M>>));
  #pragma GCC unroll 12
  for (int i = 0; i < k; ++i) {
    double s = b[i];
    #pragma GCC unroll 12
    for (int l = 0; l < i; ++l) s -= L[i][l] * b[l];
    b[i] = inv ? s * inv[i] : s;
  }
}
template <int K, class M>
void upper_solve(const M& L, const double* inv, int k_, double* b) {
  const int k = K > 0 ? K : std::min(k_, static_cast<int>(std::extent_v<std::remove_cvref_t<M>>));
  #pragma GCC unroll 12
  for (int i = k - 1; i >= 0; --i) {
    double s = b[i];
    #pragma GCC unroll 12
    for (int l = i + 1; l < k; ++l) s -= L[l][i] * b[l];
    b[i] = inv ? s * inv[i] : s;
  }
}

// LDLᵀ ← LDLᵀ + σvvᵀ, σ = ±1 (v is overwritten; id = 1/D kept): Gill, Golub, Murray and
// Saunders' method C1. A downdate fails (false, L and D garbage) when a pivot would lose more
// than 8 digits: S then is (nearly) singular and is refactorised.
template <int K>
bool rank_one(double (&L)[6][6], double* id, int m_, double* v, double sigma) {
  const int m = K > 0 ? K : m_;
  double a = sigma;
  #pragma GCC unroll 12
  for (int j = 0; j < m; ++j) {
    const double p = v[j], d = L[j][j];
    const double dn = d + a * p * p;
    if (!(dn > 1e-8 * d)) return false;
    const double idn = 1.0 / dn, b = p * a * idn;
    a *= d * idn;
    L[j][j] = dn;
    id[j] = idn;
    #pragma GCC unroll 12
    for (int i = j + 1; i < m; ++i) {
      v[i] -= p * L[i][j];
      L[i][j] += b * v[i];
    }
  }
  return true;
}

}  // namespace

template <int N, int M>
typename Kkt<N, M>::Init Kkt<N, M>::init(const Problem& p) {
  n_ = static_cast<int>(p.lower.size());  // = N when N > 0
  m_ = p.task_dim();
  have_factor_ = false;
  updates_ = true;
  Jd_ = p.J.data();
  s_scale_ = -1.0;
  const double* Hd = p.H.data();  // n × n, column-major
  // NaN or ±∞ anywhere: then some v·0 is NaN. Summed per row of J (short independent chains: one
  // chain over every value would put ~60 dependent adds on the critical path).
  double z[6] = {}, zl = 0.0, zu = 0.0;
  bmax_ = rmax_ = 0.0;
  for (int i = 0; i < n(); ++i) {
    for (int k = 0; k < m(); ++k) z[k] += j(i, k) * 0.0;
    zl += p.lower(i) * 0.0;
    zu += p.upper(i) * 0.0;
    bmax_ = std::max({bmax_, std::abs(p.lower(i)), std::abs(p.upper(i))});
  }
  for (int k = 0; k < m(); ++k) {
    z[k] += p.rdot(k) * 0.0;
    rmax_ = std::max(rmax_, std::abs(p.rdot(k)));
  }
  // Diagonal: the n − 1 runs of n entries between consecutive diagonal entries all ±0 (then
  // finite; the diagonal itself is probed).
  std::uint64_t off = 0;
  for (int c = 0; c + 1 < n(); ++c)
    for (int k = 1; k <= n(); ++k) off |= std::bit_cast<std::uint64_t>(Hd[c * (n() + 1) + k]);
  diagonal_ = (off & ~kSign) == 0;
  if (diagonal_)
    for (int i = 0; i < n(); ++i) zl += Hd[i * (n() + 1)] * 0.0;
  else
    zu += (p.H.array() * 0.0).sum();
  double probe = zl + zu;
  for (int k = 0; k < m(); ++k) probe += z[k];
  if (!(probe == 0.0)) return Init::non_finite;
  if (diagonal_) {
    for (int i = 0; i < n(); ++i) {
      h_[i] = p.H(i, i);
      if (!(h_[i] > 0.0)) return Init::not_convex;
      ish_[i] = 1.0 / std::sqrt(h_[i]);
      for (int k = 0; k < m(); ++k) Jh_[i][k] = j(i, k) * ish_[i];
    }
    return Init::ok;
  }
  // Dense H, factorised once per step: H = LLᵀ, Ĵᵀ = L⁻¹Jᵀ, G = JH⁻¹Jᵀ = ĴĴᵀ.
  for (int i = 0; i < n(); ++i)
    for (int j = 0; j < n(); ++j) H_[i][j] = LH_[i][j] = p.H(i, j);
  if (!cholesky<N>(LH_, n(), 0.0, iLH_)) return Init::not_convex;
  for (int k = 0; k < m(); ++k) {
    double col[kMaxJoints] = {};
    for (int i = 0; i < n(); ++i) col[i] = j(i, k);
    lower_solve<N>(LH_, iLH_, n(), col);
    for (int i = 0; i < n(); ++i) Jh_[i][k] = col[i];
  }
  gram(~Mask{0}, G_);
  return Init::ok;
}

template <int N, int M>
void Kkt<N, M>::init_identity(const Problem& p) {
  n_ = static_cast<int>(p.lower.size());  // = N when N > 0
  m_ = p.task_dim();
  have_factor_ = false;
  updates_ = false;
  diagonal_ = true;
  Jd_ = p.J.data();
  s_scale_ = -1.0;
  for (int i = 0; i < n(); ++i) {
    h_[i] = ish_[i] = 1.0;
    for (int k = 0; k < m(); ++k) Jh_[i][k] = j(i, k);
  }
}

// Σ ĵᵢĵᵢᵀ over the joints of `free` (lower triangle; both factorisations keep Ĵ in Jh_).
template <int N, int M>
void Kkt<N, M>::gram(Mask free, double (&S)[6][6]) const {
  double T[6][6];  // local: no aliasing with Jh_ in the hot loop
  std::memset(T, 0, sizeof T[0] * m());
  for (int i = 0; i < n(); ++i) {
    if (!(free >> i & 1u)) continue;
    const double* v = Jh_[i];
    for (int k = 0; k < m(); ++k)
      for (int l = 0; l <= k; ++l) T[k][l] += v[k] * v[l];
  }
  std::memcpy(S, T, sizeof T[0] * m());  // whole rows: a triangle's loop costs ~9 instructions an entry
}

// Largest diagonal of ĴĴᵀ (S with every joint free): the rank scale, computed when first needed
// (with every joint free S's own diagonal is that scale).
template <int N, int M>
double Kkt<N, M>::rank_scale(Mask free) {
  if (free == all_free()) return 0.0;
  if (s_scale_ < 0.0) {
    s_scale_ = 0.0;
    for (int k = 0; k < m(); ++k) {
      double s = 0.0;
      for (int i = 0; i < n(); ++i) s += Jh_[i][k] * Jh_[i][k];
      s_scale_ = std::max(s_scale_, s);
    }
  }
  return s_scale_;
}

template <int N, int M>
bool Kkt<N, M>::refactor_diagonal(Mask free) {
  factored_ = free;
  have_factor_ = true;
  double S[6][6];  // local: no aliasing with the members in the hot loop
  gram(free, S);
  return factor_s(S, rank_scale(free));
}

template <int N, int M>
bool Kkt<N, M>::factor_diagonal(Mask free) {
  if (have_factor_ && rank_ == m()) {
    if (free == factored_) return true;
    if (!updates_) return refactor_diagonal(free);
    const Mask diff = free ^ factored_;
    if ((diff & (diff - 1)) == 0) {  // one joint enters or leaves F: S ± ĵĵᵀ
      const int i = __builtin_ctz(diff);
      double v[6];
      for (int k = 0; k < m(); ++k) v[k] = Jh_[i][k];
      if (rank_one<M>(L_, iL_, m(), v, (free & diff) ? 1.0 : -1.0)) {
        factored_ = free;
        return true;
      }
    }
  }
  return refactor_diagonal(free);
}

// S = LDLᵀ into L_, iL_; pivoted (rank-revealing) Cholesky S(π,π) = LLᵀ with L m × rank when a
// pivot falls below kRankTol of the largest diagonal.
template <int N, int M>
bool Kkt<N, M>::factor_s(const double (&S)[6][6], double scale) {
  double dmax = scale;
  for (int k = 0; k < m(); ++k) dmax = std::max(dmax, S[k][k]);
  double L[6][6];  // local: no aliasing with the members in the hot loop
  std::memcpy(L, S, sizeof L[0] * m());
  rank_ = m();
  if (ldlt<M>(L, m(), kRankTol * dmax, iL_)) {
    std::memcpy(L_, L, sizeof L[0] * m());
    return true;
  }
  for (int k = 0; k < m(); ++k) {
    perm_[k] = k;
    for (int l = 0; l <= k; ++l) L_[k][l] = L_[l][k] = S[k][l];
  }
  rank_ = 0;
  for (int j = 0; j < m(); ++j) {
    int piv = j;
    for (int i = j + 1; i < m(); ++i)
      if (L_[i][i] > L_[piv][piv]) piv = i;
    if (!(L_[piv][piv] > kRankTol * dmax)) break;
    if (piv != j) {
      for (int c = 0; c < m(); ++c) std::swap(L_[j][c], L_[piv][c]);
      for (int r = 0; r < m(); ++r) std::swap(L_[r][j], L_[r][piv]);
      std::swap(perm_[j], perm_[piv]);
    }
    const double d = std::sqrt(L_[j][j]);
    L_[j][j] = d;
    for (int i = j + 1; i < m(); ++i) L_[i][j] /= d;
    for (int i = j + 1; i < m(); ++i)  // trailing block, kept symmetric
      for (int l = j + 1; l < m(); ++l) L_[i][l] -= L_[i][j] * L_[l][j];
    for (int l = j + 1; l < m(); ++l) L_[j][l] = 0.0;
    rank_ = j + 1;
  }
  for (int j = rank_; j < m(); ++j)
    for (int i = 0; i < m(); ++i) L_[i][j] = 0.0;
  for (int a = 0; a < rank_; ++a)
    for (int b = 0; b <= a; ++b) {
      double s = 0.0;
      for (int i = 0; i < m(); ++i) s += L_[i][a] * L_[i][b];
      LtL_[a][b] = s;
    }
  if (rank_ > 0) cholesky<0>(LtL_, rank_, 0.0, iLtL_);  // LᵀL is SPD: L has a nonzero diagonal
  return false;
}

// λ = S⁻¹b, or S⁺b = Pᵀ L (LᵀL)⁻² Lᵀ P b when rank < m (b overwritten).
template <int N, int M>
void Kkt<N, M>::apply_inverse(double* b, double* lam) const {
  if (rank_ == m()) {
    lower_solve<M>(L_, nullptr, m(), b);
    for (int k = 0; k < m(); ++k) b[k] *= iL_[k];
    upper_solve<M>(L_, nullptr, m(), b);
    for (int k = 0; k < m(); ++k) lam[k] = b[k];
    return;
  }
  double c[6], t[6];
  for (int i = 0; i < m(); ++i) c[i] = b[perm_[i]];
  for (int a = 0; a < rank_; ++a) {
    double s = 0.0;
    for (int i = 0; i < m(); ++i) s += L_[i][a] * c[i];
    t[a] = s;
  }
  for (int rep = 0; rep < 2; ++rep) {
    lower_solve<0>(LtL_, iLtL_, rank_, t);
    upper_solve<0>(LtL_, iLtL_, rank_, t);
  }
  for (int i = 0; i < m(); ++i) {
    double s = 0.0;
    for (int a = 0; a < std::min(i + 1, rank_); ++a) s += L_[i][a] * t[a];
    lam[perm_[i]] = s;
  }
}

template <int N, int M>
int Kkt<N, M>::solve(Mask free, const double* xfix, const double* r, double* x, double* lam) {
  double b[6];
  if (free == 0) {
    // Nothing free: λ is the least-squares fit of Jᵀλ ≈ Hθ̇, λ = (JJᵀ)⁺JHθ̇.
    double S[6][6] = {};
    for (int i = 0; i < n(); ++i) x[i] = xfix[i];
    for (int k = 0; k < m(); ++k) {
      double s = 0.0;
      for (int i = 0; i < n(); ++i) s += j(i, k) * hx(i, x);
      b[k] = s;
      for (int l = 0; l <= k; ++l) {
        double t = 0.0;
        for (int i = 0; i < n(); ++i) t += j(i, k) * j(i, l);
        S[k][l] = t;
      }
    }
    have_factor_ = false;
    factor_s(S, 0.0);
    apply_inverse(b, lam);
    return 0;
  }
  for (int k = 0; k < m(); ++k) b[k] = r[k];
  if (diagonal_) {
    for (int i = 0; i < n(); ++i)
      if (!(free >> i & 1u))
        for (int k = 0; k < m(); ++k) b[k] -= j(i, k) * xfix[i];
    factor_diagonal(free);
    apply_inverse(b, lam);
    for (int i = 0; i < n(); ++i) {
      if (!(free >> i & 1u)) {
        x[i] = xfix[i];
        continue;
      }
      double s = 0.0;
      for (int k = 0; k < m(); ++k) s += Jh_[i][k] * lam[k];
      x[i] = ish_[i] * s;
    }
    return rank_;
  }
  // Dense H, W = H⁻¹, A = fixed joints: uₐ = L⁻¹eₐ, so W_ab = uₐ·u_b and Pₐ = JWeₐ = Ĵuₐ;
  // LA LAᵀ = W_AA, Vᵀ = LA⁻¹P_Aᵀ, S = G − VVᵀ, c = LA⁻¹ξ_A, Sλ = r − P_A W_AA⁻¹ ξ_A = r − Vc,
  // ν_A = LA⁻ᵀ(c − Vᵀλ) (= μ_A), θ̇ = W(Jᵀλ + E_A ν_A) = L⁻ᵀ(Ĵᵀλ + Σₐ uₐνₐ).
  int na = 0, aidx[kMaxJoints] = {};
  for (int i = 0; i < n(); ++i)
    if (!(free >> i & 1u)) aidx[na++] = i;
  double u[kMaxJoints][kMaxJoints], LA[kMaxJoints][kMaxJoints], iLA[kMaxJoints], V[kMaxJoints][6], c[kMaxJoints];
  for (int a = 0; a < na; ++a) {
    const int j = aidx[a];
    for (int i = 0; i < n(); ++i) u[a][i] = 0.0;
    for (int i = j; i < n(); ++i) {  // forward substitution from row j (u = 0 above it)
      double t = i == j ? 1.0 : 0.0;
      for (int l = j; l < i; ++l) t -= LH_[i][l] * u[a][l];
      u[a][i] = t / LH_[i][i];
    }
    for (int e = 0; e <= a; ++e) {
      double t = 0.0;
      for (int i = aidx[a]; i < n(); ++i) t += u[a][i] * u[e][i];
      LA[a][e] = t;
    }
    for (int k = 0; k < m(); ++k) {
      double t = 0.0;
      for (int i = j; i < n(); ++i) t += Jh_[i][k] * u[a][i];
      V[a][k] = t;  // Pₐ for now
    }
    c[a] = xfix[j];
  }
  cholesky<0>(LA, na, 0.0, iLA);  // a principal block of W = H⁻¹ > 0
  lower_solve<0>(LA, iLA, na, c);
  for (int k = 0; k < m(); ++k) {
    double col[kMaxJoints] = {};
    for (int a = 0; a < na; ++a) col[a] = V[a][k];
    lower_solve<0>(LA, iLA, na, col);
    for (int a = 0; a < na; ++a) V[a][k] = col[a];
    for (int a = 0; a < na; ++a) b[k] -= V[a][k] * c[a];
  }
  double S[6][6] = {};
  for (int k = 0; k < m(); ++k)
    for (int l = 0; l <= k; ++l) {
      double s = G_[k][l];
      for (int a = 0; a < na; ++a) s -= V[a][k] * V[a][l];
      S[k][l] = s;
    }
  have_factor_ = false;
  factor_s(S, rank_scale(free));
  apply_inverse(b, lam);
  double nu[kMaxJoints];
  for (int a = 0; a < na; ++a) {
    double s = c[a];
    for (int k = 0; k < m(); ++k) s -= V[a][k] * lam[k];
    nu[a] = s;
  }
  upper_solve<0>(LA, iLA, na, nu);
  for (int i = 0; i < n(); ++i) {
    double s = 0.0;
    for (int k = 0; k < m(); ++k) s += Jh_[i][k] * lam[k];
    for (int a = 0; a < na; ++a) s += u[a][i] * nu[a];
    x[i] = s;
  }
  upper_solve<N>(LH_, iLH_, n(), x);
  for (int a = 0; a < na; ++a) x[aidx[a]] = xfix[aidx[a]];
  return rank_;
}

template <int N, int M>
double Kkt<N, M>::hx(int i, const double* x) const {
  if (diagonal_) return h_[i] * x[i];
  double g = 0.0;
  for (int j = 0; j < n(); ++j) g += H_[i][j] * x[j];
  return g;
}

template <int N, int M>
double Kkt<N, M>::mu(int i, const double* x, const double* lam) const {
  double g = hx(i, x);
  for (int k = 0; k < m(); ++k) g -= j(i, k) * lam[k];
  return g;
}

template <int N, int M>
double Kkt<N, M>::task_residual(const double* x, const double* r) const {
  double worst = 0.0;
  for (int k = 0; k < m(); ++k) {
    double s = -r[k];
    for (int i = 0; i < n(); ++i) s += j(i, k) * x[i];
    worst = std::max(worst, std::abs(s));
  }
  return worst;
}

template class Kkt<7, 3>;
template class Kkt<7, 6>;
template class Kkt<0, 0>;

}  // namespace ikb::qp
