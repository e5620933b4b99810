// Parity with the independent numpy reference: vectors written by generate_vectors.py into data/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "landguide/landguide.hpp"
#include "test_support.hpp"

namespace lg = landguide;

namespace {

constexpr double kTol = 1e-9;  // normwise: max |got - want| / max(1, ||want||_inf)

// A CSV table with a header line naming the columns; every cell a number.
class Csv {
 public:
  explicit Csv(const std::string& file) {
    std::ifstream in(std::string(LANDGUIDE_TEST_DATA_DIR) + "/" + file);
    std::string line, cell;
    if (!std::getline(in, line)) return;
    std::stringstream header(line);
    for (std::size_t col = 0; std::getline(header, cell, ','); ++col) index_[cell] = col;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      std::vector<double> row;
      std::stringstream ss(line);
      while (std::getline(ss, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
      rows_.push_back(row);
    }
  }
  std::size_t size() const { return rows_.size(); }
  std::size_t columns() const { return index_.size(); }
  const std::vector<double>& row(std::size_t i) const { return rows_[i]; }
  double get(std::size_t i, const std::string& name) const { return rows_[i].at(index_.at(name)); }
  int get_int(std::size_t i, const std::string& name) const { return static_cast<int>(get(i, name)); }
  // Consecutive columns, e.g. vec(i, {"S1", "S2", "S3"}).
  std::vector<double> vec(std::size_t i, const std::vector<std::string>& names) const {
    std::vector<double> v;
    for (const auto& n : names) v.push_back(get(i, n));
    return v;
  }

 private:
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<double>> rows_;
};

double normwise_error(const std::vector<double>& got, const std::vector<double>& want) {
  double diff = 0.0, scale = 1.0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const double d = std::abs(got.at(i) - want[i]);
    if (!(d <= diff)) diff = d;  // a NaN difference propagates
    scale = std::max(scale, std::abs(want[i]));
  }
  return diff / scale;
}

std::vector<double> to_vec(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }
std::vector<double> to_vec(const lg::Kinematics& k) { return {k.r_xy_dot, k.r_z_dot, k.psi_dot, k.theta, k.r}; }
std::vector<double> to_vec(const lg::Gains& g) { return {g.k_a, g.k_b, g.k_c, g.k_1, g.k_2, g.k_3}; }

const std::vector<std::string> kGainCols = {"k_a", "k_b", "k_c", "k_1", "k_2", "k_3"};

void check_shape(const Csv& csv, std::size_t min_rows) {
  ASSERT_GE(csv.size(), min_rows) << "missing or short vector file in " << LANDGUIDE_TEST_DATA_DIR;
  for (std::size_t i = 0; i < csv.size(); ++i) ASSERT_EQ(csv.row(i).size(), csv.columns()) << "row " << i;
}

lg::EngagementState state_of(const Csv& csv, std::size_t i) {
  lg::EngagementState s;
  for (const auto& f : lgtest::kStateFields) s.*f.member = csv.get(i, f.name);
  return s;
}

lg::Gains gains_of(const Csv& csv, std::size_t i, const std::string& suffix = "") {
  return {csv.get(i, "k_a" + suffix), csv.get(i, "k_b" + suffix), csv.get(i, "k_c" + suffix),
          csv.get(i, "k_1" + suffix), csv.get(i, "k_2" + suffix), csv.get(i, "k_3" + suffix)};
}

lg::Limits limits_of(const Csv& csv, std::size_t i) {
  lg::Limits l;
  l.v_p_dot_max = csv.get(i, "v_p_dot_max");
  l.alpha_p_dot_max = csv.get(i, "alpha_p_dot_max");
  l.gamma_dot_max = csv.get(i, "gamma_dot_max");
  l.v_p_min = csv.get(i, "v_p_min");
  l.cos_gamma_min = csv.get(i, "cos_gamma_min");
  l.turn_around = csv.get_int(i, "turn_around") != 0;
  return l;
}

}  // namespace

// Kinematics, S (Eq. Sdefn / Sdefn2i / Sdefn2ii), A and B (Eqs. matrixformA-B), U = A^-1 B (Eq. input) and
// Algorithm 1, term by term and through evaluate_law.
TEST(ReferenceParity, LawVectors) {
  const Csv csv("law_vectors.csv");
  check_shape(csv, 100);
  std::uint32_t flags_seen = 0;
  for (std::size_t i = 0; i < csv.size(); ++i) {
    SCOPED_TRACE("law_vectors.csv row " + std::to_string(i));
    const lg::EngagementState s = state_of(csv, i);
    lg::LawParams p;
    p.surface = static_cast<lg::Surface>(csv.get_int(i, "surface"));
    p.gains = gains_of(csv, i);
    p.theta_des = csv.get(i, "theta_des");
    p.zeta_des = csv.get(i, "zeta_des");
    p.xi = csv.get(i, "xi");
    p.n = csv.get_int(i, "n");
    p.m = csv.get_int(i, "m");
    p.limits = limits_of(csv, i);
    const auto want_flags = static_cast<std::uint32_t>(csv.get_int(i, "flags"));
    flags_seen |= want_flags;

    const lg::Kinematics kin = lg::kinematics(s);
    EXPECT_LE(normwise_error(to_vec(kin), csv.vec(i, {"r_xy_dot", "r_z_dot", "psi_dot", "theta", "r"})), kTol);
    const Eigen::Vector3d sv = lg::sliding_variables(s, kin, p);
    EXPECT_LE(normwise_error(to_vec(sv), csv.vec(i, {"S1", "S2", "S3"})), kTol);
    Eigen::Matrix3d a;
    Eigen::Vector3d b;
    lg::matrices(s, kin, p, sv, a, b);
    std::vector<double> a_row_major;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) a_row_major.push_back(a(r, c));
    EXPECT_LE(normwise_error(a_row_major, csv.vec(i, {"A00", "A01", "A02", "A10", "A11", "A12", "A20", "A21", "A22"})),
              kTol);
    EXPECT_LE(normwise_error(to_vec(b), csv.vec(i, {"B0", "B1", "B2"})), kTol);

    Eigen::Vector3d u;
    ASSERT_EQ(lg::solve_command(a, b, p.guards.rcond_min, u), lg::Result::Ok);
    EXPECT_LE(normwise_error(to_vec(u), csv.vec(i, {"u_raw0", "u_raw1", "u_raw2"})), kTol);
    std::uint32_t flags = 0;
    lg::apply_algorithm1(s, p.limits, u, flags);
    EXPECT_LE(normwise_error(to_vec(u), csv.vec(i, {"u0", "u1", "u2"})), kTol);
    EXPECT_EQ(flags, want_flags);

    lg::LawOutput out;
    ASSERT_EQ(lg::evaluate_law(s, p, out), lg::Result::Ok);
    EXPECT_EQ(out.status, lg::Result::Ok);
    EXPECT_LE(normwise_error(to_vec(out.kin), to_vec(kin)), 0.0);
    EXPECT_LE(normwise_error(to_vec(out.sliding), to_vec(sv)), 0.0);
    EXPECT_LE(normwise_error(to_vec(out.u_raw), csv.vec(i, {"u_raw0", "u_raw1", "u_raw2"})), kTol);
    EXPECT_LE(normwise_error(to_vec(out.u), csv.vec(i, {"u0", "u1", "u2"})), kTol);
    EXPECT_EQ(out.flags, want_flags);
  }
  // The vectors exercise every guard and clamp of Algorithm 1, and the turn-around.
  EXPECT_EQ(flags_seen, 31u | lg::kFlagTurnAround);
}

// Section III-D selection (k_a = c / max(r_xy0, floor), ratios, Eq. tR1 and the k_1 condition, equal times).
TEST(ReferenceParity, GainVectors) {
  const Csv csv("gain_vectors.csv");
  check_shape(csv, 100);
  for (std::size_t i = 0; i < csv.size(); ++i) {
    SCOPED_TRACE("gain_vectors.csv row " + std::to_string(i));
    lg::LawParams p;
    p.surface = static_cast<lg::Surface>(csv.get_int(i, "surface"));
    p.theta_des = csv.get(i, "theta_des");
    p.zeta_des = csv.get(i, "zeta_des");
    p.xi = csv.get(i, "xi");
    p.n = csv.get_int(i, "n");
    p.m = csv.get_int(i, "m");
    lg::GainFactors f;
    f.c = csv.get(i, "c");
    f.kb_over_ka = csv.get(i, "kb_over_ka");
    f.kc_over_ka = csv.get(i, "kc_over_ka");
    f.k1_margin = csv.get(i, "k1_margin");
    f.k_min = csv.get(i, "k_min");
    const lg::Gains g = lg::select_gains(state_of(csv, i), p, f, csv.get(i, "r_xy_floor"));
    EXPECT_LE(normwise_error(to_vec(g), csv.vec(i, kGainCols)), kTol);
  }
}

// The state machine: phase, stage, gains in force, command and flags at every step of every sequence.
TEST(ReferenceParity, GuidanceSequences) {
  const Csv configs("guidance_configs.csv");
  const Csv steps("guidance_sequences.csv");
  check_shape(configs, 4);
  check_shape(steps, 100);
  std::size_t row = 0;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    lg::GuidanceConfig c;
    c.scheme = configs.get_int(k, "two_phase") != 0 ? lg::Scheme::TwoPhase : lg::Scheme::OnePhase;
    c.tuning = configs.get_int(k, "multistage") != 0 ? lg::Tuning::MultiStage : lg::Tuning::Fixed;
    c.theta_des = configs.get(k, "theta_des");
    c.zeta_des = configs.get(k, "zeta_des");
    c.xi = configs.get(k, "xi");
    c.r_switch_m = configs.get(k, "r_switch");
    c.n = configs.get_int(k, "n");
    c.m = configs.get_int(k, "m");
    c.limits = limits_of(configs, k);
    c.gains = gains_of(configs, k);
    c.gains_phase2 = gains_of(configs, k, "_p2");
    lg::MultiStageRule& r = c.multistage;
    r.factors.c = configs.get(k, "c");
    r.factors.kb_over_ka = configs.get(k, "kb_over_ka");
    r.factors.kc_over_ka = configs.get(k, "kc_over_ka");
    r.factors.k1_margin = configs.get(k, "k1_margin");
    r.factors.k_min = configs.get(k, "k_min");
    r.stage_shrink_ratio = configs.get(k, "stage_shrink_ratio");
    r.stage_regrow_m = configs.get(k, "stage_regrow_m");
    r.r_xy_floor_m = configs.get(k, "r_xy_floor");
    r.final_kb_over_ka = configs.get(k, "final_kb_over_ka");
    r.final_kc_over_ka = configs.get(k, "final_kc_over_ka");
    lg::Guidance guidance(c);
    ASSERT_TRUE(guidance.ok()) << guidance.config_check().message;

    const int seq = configs.get_int(k, "seq");
    std::size_t n_steps = 0;
    for (; row < steps.size() && steps.get_int(row, "seq") == seq; ++row, ++n_steps) {
      SCOPED_TRACE("sequence " + std::to_string(seq) + " step " + std::to_string(steps.get_int(row, "step")));
      lg::Command out;
      ASSERT_EQ(guidance.step(state_of(steps, row), out), lg::Result::Ok);
      EXPECT_EQ(out.phase, steps.get_int(row, "phase"));
      EXPECT_EQ(out.stage, steps.get_int(row, "stage"));
      EXPECT_EQ(out.flags, static_cast<std::uint32_t>(steps.get_int(row, "flags")));
      EXPECT_LE(normwise_error(to_vec(out.gains), steps.vec(row, kGainCols)), kTol);
      EXPECT_LE(normwise_error(to_vec(out.u_raw), steps.vec(row, {"u_raw0", "u_raw1", "u_raw2"})), kTol);
      EXPECT_LE(normwise_error({out.v_p_dot, out.alpha_p_dot, out.gamma_dot}, steps.vec(row, {"u0", "u1", "u2"})),
                kTol);
    }
    EXPECT_GE(n_steps, 10u) << "sequence " << seq;
  }
  EXPECT_EQ(row, steps.size()) << "sequence rows not in config order";
}
