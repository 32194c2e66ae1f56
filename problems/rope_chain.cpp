// rope-chain: a rope of n point masses joined by springs, hanging from an anchor pinned
// at the origin (2D, y up). Springs join anchor-p1, p1-p2, ..., p(n-1)-pn. The rope's
// length L, mass M, stiffness K and damping C are fixed, so n changes resolution, not
// physics: segment rest length l0 = L/n, particle mass m = M/n, spring stiffness k = n K
// and dashpot c = n C (springs and dashpots in series). For the spring from p_i to p_j
// with D = q_j - q_i, d = |D|, u = D/d and stretch rate d' = u . (v_j - v_i):
//   force on p_j = -(k (d - l0) + c d') u = -(force on p_i);  plus gravity -m g y_hat.
// With pin_both_ends, pn is pinned at (0.8 L, 0): f gives it q' = 0 and a = 0.
// With pinned=false there is no anchor spring: a free chain of n masses and n - 1 springs.
// Its only external force is gravity, so the total momentum P = m sum v_i changes exactly
// by the impulse -M g t y_hat (conserved when g = 0), and the angular momentum about the
// centre of mass R, L = m sum (q_i - R) x (v_i - V), is conserved (central pair forces,
// uniform gravity): the invariants momentum_x, momentum_y (g = 0 only) and
// angular_momentum_cm. `spin` starts the free chain turning about R at that rate
// (v_i = spin z_hat x (q_i - R)), so L0 = m spin l0^2 n (n^2 - 1)/12 and P0 = 0.
// State s = [q; v], q = [x1, y1, ..., xn, yn], v = [vx1, vy1, ...]; dim 4n.
// Start: at rest (free: turning at `spin`), straight along +x, p_i at (i s l0, 0), s the
// initial_stretch (1: unstretched; > 1 sets every longitudinal mode ringing) (pin_both_ends:
// evenly spaced to 0.8 L, so the springs start compressed to 0.8 l0 and the slack rope sags).
// Energy E = sum m|v|^2/2 + sum k (d - l0)^2/2 + sum m g y (conserved when C = 0); E0 can
// be 0, so the energy scale is M g L. Highest frequency ~ 2 n sqrt(K/M): the stiff scene.
// f is one O(n) pass with no allocation; the Jacobian is block tridiagonal (sparse).
// Source: the course notes, "Spring-Mass Structures" and "More CForcer Objects: Springs".
#include <cmath>
#include <numbers>

#include "problems/problem.h"
#include "support/band_matrix.h"
#include "support/errors.h"

namespace solverlab {
namespace {

class RopeChain final : public Problem {
 public:
  explicit RopeChain(const Parameters& p)
      : Problem(p),
        n_(int(p.get_integer("masses"))),
        L_(p.get("length")),
        M_(p.get("total_mass")),
        K_(p.get("stiffness")),
        g_(p.get("gravity")),
        pinned_(p.get_flag("pin_both_ends")),
        anchored_(p.get_flag("pinned")),
        spin_(p.get("spin")),
        stretch_(p.get("initial_stretch")),
        l0_(L_ / n_),
        m_(M_ / n_),
        k_(n_ * K_),
        c_(n_ * p.get("damping")) {}

  // The anchor spring's fixed end, at the origin (pinned=false: a free chain, none).
  std::optional<PlanePoint> anchor() const override {
    return anchored_ ? std::optional<PlanePoint>(PlanePoint{0, 0}) : std::nullopt;
  }
  std::string name() const override { return "rope-chain"; }
  std::vector<std::string> component_names() const override {
    std::vector<std::string> names(size_t(4) * n_);
    for (int i = 0; i < n_; ++i) {
      const std::string id = std::to_string(i + 1);
      names[2 * i] = "x" + id;
      names[2 * i + 1] = "y" + id;
      names[2 * n_ + 2 * i] = "vx" + id;
      names[2 * n_ + 2 * i + 1] = "vy" + id;
    }
    return names;
  }
  int dim() const override { return 4 * n_; }
  State initial_state() const override {
    State s = State::Zero(dim());
    const double spacing = pinned_ ? 0.8 * L_ / n_ : stretch_ * l0_;
    for (int i = 0; i < n_; ++i) s[2 * i] = (i + 1) * spacing;
    const double centre = (n_ + 1) * l0_ / 2;  // spin != 0 only when free: spacing = l0 (stretch 1)
    for (int i = 0; i < n_; ++i) s[2 * n_ + 2 * i + 1] = spin_ * (s[2 * i] - centre);
    return s;
  }

  int position_count() const override { return 2 * n_; }
  bool forces_depend_on_velocity() const override { return c_ > 0; }
  void acceleration(double, ConstVector q, ConstVector v, Vector a) const override {
    for (int i = 0; i < n_; ++i) {
      a[2 * i] = 0;
      a[2 * i + 1] = -g_;
    }
    const double inv_m = 1 / m_;
    for (int j = first_spring(); j < n_; ++j) {  // spring j joins p(j-1) (the anchor for j = 0) to p(j)
      double dx = q[2 * j], dy = q[2 * j + 1], dvx = v[2 * j], dvy = v[2 * j + 1];
      if (j > 0) {
        dx -= q[2 * j - 2], dy -= q[2 * j - 1], dvx -= v[2 * j - 2], dvy -= v[2 * j - 1];
      }
      const double d = std::sqrt(dx * dx + dy * dy), ux = dx / d, uy = dy / d;
      const double tension = k_ * (d - l0_) + c_ * (ux * dvx + uy * dvy);
      const double fx = tension * ux * inv_m, fy = tension * uy * inv_m;
      a[2 * j] -= fx, a[2 * j + 1] -= fy;
      if (j > 0) a[2 * j - 2] += fx, a[2 * j - 1] += fy;
    }
    if (pinned_) a[2 * n_ - 2] = a[2 * n_ - 1] = 0;
  }
  void f(double t, const State& s, State& sdot) const override {
    const Eigen::Index p = 2 * n_;
    sdot.head(p) = s.tail(p);
    acceleration(t, s.head(p), s.tail(p), sdot.tail(p));
    if (pinned_) sdot[p - 2] = sdot[p - 1] = 0;  // held in place whatever its velocity says
  }

  bool has_energy() const override { return true; }
  double energy(const State& s) const override {
    const Eigen::Index p = 2 * n_;
    double e = 0.5 * m_ * s.tail(p).squaredNorm();
    for (int j = 0; j < n_; ++j) {
      e += m_ * g_ * s[2 * j + 1];
      if (j < first_spring()) continue;
      const double dx = s[2 * j] - (j > 0 ? s[2 * j - 2] : 0.0);
      const double dy = s[2 * j + 1] - (j > 0 ? s[2 * j - 1] : 0.0);
      const double stretch = std::sqrt(dx * dx + dy * dy) - l0_;
      e += 0.5 * k_ * stretch * stretch;
    }
    return e;
  }
  // The free chain's invariants (none when pinned: the anchor's force is external).
  std::vector<std::string> invariant_names() const override {
    if (anchored_) return {};
    if (g_ > 0) return {"momentum_x", "angular_momentum_cm"};
    return {"momentum_x", "momentum_y", "angular_momentum_cm"};
  }
  double invariant(int index, const State& s) const override {
    const auto names = invariant_names();
    if (index < 0 || index >= int(names.size())) return Problem::invariant(index, s);
    const Eigen::Index p = 2 * n_;
    double px = 0, py = 0, rx = 0, ry = 0;
    for (int i = 0; i < n_; ++i) px += s[p + 2 * i], py += s[p + 2 * i + 1], rx += s[2 * i], ry += s[2 * i + 1];
    if (names[size_t(index)] == "momentum_x") return m_ * px;
    if (names[size_t(index)] == "momentum_y") return m_ * py;
    rx /= n_, ry /= n_, px /= n_, py /= n_;  // R and V
    double l = 0;
    for (int i = 0; i < n_; ++i)
      l += (s[2 * i] - rx) * (s[p + 2 * i + 1] - py) - (s[2 * i + 1] - ry) * (s[p + 2 * i] - px);
    return m_ * l;
  }
  // E0 = 0 for the straight rope at rest: M g L is the scale of the fall (K L^2 if g = 0).
  double energy_scale(const State&) const override { return g_ > 0 ? M_ * g_ * L_ : K_ * L_ * L_; }

  bool has_jacobian() const override { return true; }
  bool jacobian_is_sparse() const override { return true; }
  void jacobian(double t, const State& s, Eigen::MatrixXd& J) const override {
    Eigen::SparseMatrix<double> sparse;
    sparse_jacobian(t, s, sparse);
    J = Eigen::MatrixXd(sparse);
  }
  // Per spring, with P = I - u u^T: dF_j/dD = -k [(1 - l0/d) I + (l0/d) u u^T]
  //   - (c/d) [u (P dv)^T + d' P],  dF_j/d(dv) = -c u u^T; F_i = -F_j, D = q_j - q_i.
  void sparse_jacobian(double, const State& s, Eigen::SparseMatrix<double>& J) const override {
    const int p = 2 * n_;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(size_t(p) + size_t(n_) * (c_ > 0 ? 32 : 16));
    for (int i = 0; i < (pinned_ ? p - 2 : p); ++i) t.emplace_back(i, p + i, 1.0);
    for_each_acceleration_block(s, [&](int row, int col, bool of_velocity, const double (&B)[2][2]) {
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) t.emplace_back(p + row + r, (of_velocity ? p : 0) + col + c, B[r][c]);
    });
    J.resize(2 * p, 2 * p);
    J.setFromTriplets(t.begin(), t.end());  // sums the duplicates of shared particles
  }
  // Neighbours only: particle j (rows 2j, 2j+1) couples to j - 1 and j + 1, |i - j| <= 3.
  int acceleration_jacobian_bandwidth() const override { return 3; }
  void add_acceleration_jacobian(double, const State& s, double cq, double cv, BandMatrix& band) const override {
    for_each_acceleration_block(s, [&](int row, int col, bool of_velocity, const double (&B)[2][2]) {
      const double scale = of_velocity ? cv : cq;
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) band.add(row + r, col + c, scale * B[r][c]);
    });
  }

  // Calls visit(row, col, of_velocity, B) for each 2 x 2 block B of da/dq (of_velocity
  // false) or da/dv at rows row..row+1, columns col..col+1 of the position block; blocks of
  // shared particles repeat and add up.
  template <class Visit>
  void for_each_acceleration_block(const State& s, Visit visit) const {
    const int p = 2 * n_;
    auto add_block = [&](int row_particle, int col_particle, bool of_velocity, const double (&B)[2][2],
                         double sign) {
      if (pinned_ && row_particle == n_ - 1) return;  // the pinned end does not accelerate
      double scaled[2][2];
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) scaled[r][c] = sign * B[r][c] / m_;
      visit(2 * row_particle, 2 * col_particle, of_velocity, scaled);
    };
    for (int j = first_spring(); j < n_; ++j) {
      const int i = j - 1;  // -1: the anchor, which is not in the state
      const double D[2] = {s[2 * j] - (i >= 0 ? s[2 * i] : 0.0),
                           s[2 * j + 1] - (i >= 0 ? s[2 * i + 1] : 0.0)};
      const double dv[2] = {s[p + 2 * j] - (i >= 0 ? s[p + 2 * i] : 0.0),
                            s[p + 2 * j + 1] - (i >= 0 ? s[p + 2 * i + 1] : 0.0)};
      const double d = std::hypot(D[0], D[1]), u[2] = {D[0] / d, D[1] / d};
      const double rate = u[0] * dv[0] + u[1] * dv[1];
      const double Pdv[2] = {dv[0] - rate * u[0], dv[1] - rate * u[1]};
      double G[2][2], H[2][2];
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
          const double P = (r == c ? 1.0 : 0.0) - u[r] * u[c];
          G[r][c] = -k_ * ((r == c ? 1 - l0_ / d : 0.0) + l0_ / d * u[r] * u[c]) -
                    c_ / d * (u[r] * Pdv[c] + rate * P);
          H[r][c] = -c_ * u[r] * u[c];
        }
      add_block(j, j, false, G, 1);
      if (c_ > 0) add_block(j, j, true, H, 1);
      if (i >= 0) {
        add_block(j, i, false, G, -1), add_block(i, j, false, G, -1), add_block(i, i, false, G, 1);
        if (c_ > 0) add_block(j, i, true, H, -1), add_block(i, j, true, H, -1), add_block(i, i, true, H, 1);
      }
    }
  }

  // Longitudinal modes of the straight chain (the transverse stiffness k (1 - l0/d) is
  // below k whenever the springs are stretched): fixed-free with n masses,
  // 2 sqrt(k/m) sin((2n-1) pi/(2(2n+1))); fixed-fixed with n-1 free masses and n springs,
  // 2 sqrt(k/m) sin((n-1) pi/(2n)); free-free (pinned=false) with n masses and n-1 springs,
  // the same 2 sqrt(k/m) sin((n-1) pi/(2n)). sqrt(k/m) = n sqrt(K/M): grows like n sqrt(K).
  double highest_frequency() const override {
    const double w = 2 * std::sqrt(k_ / m_), pi = std::numbers::pi;
    return pinned_ || !anchored_ ? w * std::sin((n_ - 1) * pi / (2.0 * n_))
                                 : w * std::sin((2 * n_ - 1) * pi / (2.0 * (2 * n_ + 1)));
  }
  std::string time_unit() const override { return "s"; }  // SI: metres, kilograms, seconds
  std::string notes() const override {
    return "A rope of n springs and masses hanging from an anchor at the origin (y up); total\n"
           "length L, mass M, stiffness K and damping C are fixed, so n is resolution: each\n"
           "segment has rest length L/n, mass M/n, stiffness n K, dashpot n C. Starts straight\n"
           "along +x at rest and falls; with pin_both_ends the last mass is held at (0.8 L, 0)\n"
           "(slack rope, springs start at 0.8 of rest length). pinned=false removes the anchor\n"
           "spring: a free chain (n - 1 springs) whose momentum changes only by -M g t y_hat and\n"
           "whose angular momentum about its centre of mass is conserved; spin starts it turning\n"
           "about that centre (rad/s). Highest frequency ~ 2 n sqrt(K/M):\n"
           "explicit solvers need dt below ~1/(n sqrt(K/M)), the stiff scene for implicit ones.\n"
           "State: x1, y1, ..., xn, yn, then vx1, vy1, ...; energy scale M g L (E0 = 0).";
  }

 private:
  int first_spring() const { return anchored_ ? 0 : 1; }  // spring 0 is the anchor's

  int n_;
  double L_, M_, K_, g_;
  bool pinned_, anchored_;
  double spin_, stretch_;
  double l0_, m_, k_, c_;
};

}  // namespace

ProblemEntry rope_chain_problem() {
  return {"rope-chain", "n springs and masses hanging from a pin, or free (stiff, sparse Jacobian)",
          [] {
            Parameters p;
            p.integer("masses", 20, 1, 10000000, "number of point masses n (resolution)");
            p.real("length", 1, 0, 1e6, "m", "rope rest length L").min_open = true;
            p.real("total_mass", 1, 0, 1e6, "kg", "rope mass M").min_open = true;
            p.real("stiffness", 100, 0, 1e12, "N/m", "rope stiffness K (segment: n K)").min_open =
                true;
            p.real("damping", 0, 0, 1e9, "N s/m", "rope damping C on stretch rate (segment: n C)");
            p.real("gravity", 9.81, 0, 1e4, "m/s^2", "gravitational acceleration g");
            p.flag("pin_both_ends", false, "also pin the last mass, at (0.8 L, 0)");
            p.flag("pinned", true, "hang the first mass from the anchor; false: a free chain");
            p.real("spin", 0, -1e6, 1e6, "rad/s", "initial spin of the free chain about its centre of mass");
            p.real("initial_stretch", 1, 0.5, 2, "", "initial spacing over rest length (not with pin_both_ends: 0.8)");
            return p;
          },
          [](const Parameters& p) -> std::unique_ptr<Problem> {
            if (p.get_flag("pin_both_ends") && p.get_integer("masses") < 2)
              throw UsageError("rope-chain pin_both_ends=true needs masses >= 2 (got 1)");
            if (!p.get_flag("pinned") && p.get_flag("pin_both_ends"))
              throw UsageError("rope-chain pinned=false frees the chain: pin_both_ends must be false");
            if (!p.get_flag("pinned") && p.get_integer("masses") < 2)
              throw UsageError("rope-chain pinned=false needs masses >= 2 (a spring to join them)");
            if (p.get("initial_stretch") != 1 && (p.get_flag("pin_both_ends") || p.get("spin") != 0))
              throw UsageError("rope-chain initial_stretch needs pin_both_ends=false and spin=0 (got both ends pinned or a spin)");
            if (p.get_flag("pinned") && p.get("spin") != 0)
              throw UsageError("rope-chain spin needs pinned=false (it turns the free chain about its centre)");
            return std::make_unique<RopeChain>(p);
          }};
}

}  // namespace solverlab
