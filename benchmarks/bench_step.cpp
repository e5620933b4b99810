// bench_step — how long one guidance step takes, measured with std::chrono::steady_clock (no dependency).
//
// Cases (every one on a set of states generated before timing, deterministic from --seed):
//   step_default_random  Guidance::step, default config (two-phase, multi-stage), independent random states.
//                        Consecutive random states are far apart, so two steps in three start a new stage
//                        and run select_gains: the worst case of the default config, not its usual cost.
//   step_default_track   Guidance::step, default config, on synthetic approaches (engagements of --batch steps
//                        with r_xy shrinking geometrically from 20..100 m to 1..2 m, reset() at each start):
//                        stages switch as in flight (about 6 per engagement), phase 1 -> 2 once.
//   step_fixed_random    Guidance::step, fixed gains (two-phase, the paper's Table 1/2 gains), random states.
//   step_fixed_track     Guidance::step, fixed gains, the synthetic approaches.
//   evaluate_law_random  evaluate_law, one-phase surface with the Table 1 gains, random states.
//   select_gains_random  select_gains alone (what a stage switch adds), random states.
//   controller_landing   LandingController::step (with the cycle's add_fix, one in 12) replaying the inputs of a
//                        whole recorded landing: a 3 m/s straight deck, 5 Hz fixes, a follower that lags its
//                        velocity setpoint 0.4 s; every state from Approach to Done, the EKF's prediction, xi, the
//                        law, the final approach's line and the finish (a copy of the engaged controller at each
//                        landing's start).
//
// Two timings per case:
//   batch     time --batch consecutive calls with one pair of clock reads, divide by --batch; --samples
//             batches. Median and p99 over the batches (p99 of a batch mean, so it hides single slow calls).
//   per-call  time every call with its own pair of clock reads, --calls calls. The pair's own cost (clock
//             overhead) is measured the same way around nothing and reported; "net" figures subtract its
//             median. Per-call figures are quantised by the clock (vDSO clock_gettime, ns resolution).
// Cases are interleaved: one batch of each case in turn, --samples rounds; then chunks of 1000 single calls of
// each case (and of the empty case) in turn. On a shared machine a burst of load then hits every case alike.
//
// Output: a human-readable table on stderr, one JSON line on stdout (and in --json PATH if given).
// Benchmarks measure; they assert nothing about time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

#include <Eigen/LU>

#include "landguide/landguide.hpp"

#ifndef LANDGUIDE_BENCH_BUILD_TYPE
#define LANDGUIDE_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef LANDGUIDE_BENCH_CXX_FLAGS
#define LANDGUIDE_BENCH_CXX_FLAGS "unknown"
#endif
#ifndef LANDGUIDE_BENCH_COMPILER
#define LANDGUIDE_BENCH_COMPILER "unknown"
#endif

namespace {

using namespace landguide;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------------------------------
// Sink: keeps every result alive so the compiler cannot drop the work (the core is in another translation unit
// already, but the benchmark must not depend on that).
volatile double g_sink = 0.0;

template <typename T>
inline void escape(T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

inline std::int64_t ns_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
}

// ---------------------------------------------------------------------------------------------------------------
// Deterministic generator (splitmix64), independent of the standard library's distributions.
struct Rng {
  std::uint64_t s;
  explicit Rng(std::uint64_t seed) : s(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53); }
};

// The envelope: r_xy in [1, 100] m, r_z in [-100, -1] m (UAV above), psi, alpha_p, alpha_t uniform on (-pi, pi],
// gamma in [-pi/3, pi/3], v_p in [1, 10] m/s, v_t in [0, 5] m/s, |v_t_dot| <= 0.5 m/s^2, |alpha_t_dot| <= 0.1
// rad/s, |alpha_t_ddot| <= 0.02 rad/s^2.
EngagementState random_state(Rng& rng) {
  EngagementState s;
  s.r_xy = rng.uniform(1.0, 100.0);
  s.r_z = rng.uniform(-100.0, -1.0);
  s.psi = rng.uniform(-kPi, kPi);
  s.v_p = rng.uniform(1.0, 10.0);
  s.alpha_p = rng.uniform(-kPi, kPi);
  s.gamma = rng.uniform(-kPi / 3, kPi / 3);
  s.v_t = rng.uniform(0.0, 5.0);
  s.alpha_t = rng.uniform(-kPi, kPi);
  s.v_t_dot = rng.uniform(-0.5, 0.5);
  s.alpha_t_dot = rng.uniform(-0.1, 0.1);
  s.alpha_t_ddot = rng.uniform(-0.02, 0.02);
  return s;
}

std::vector<EngagementState> random_states(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<EngagementState> v;
  v.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v.push_back(random_state(rng));
  return v;
}

// Synthetic approaches: not a simulation (the law's output is not integrated), but states that evolve the way
// an approach does, so that the stage and phase logic switches as often as in flight. Each engagement has `len`
// steps; r_xy falls geometrically from r0 in [20, 100] m to r1 in [1, 2] m, the LOS elevation moves from its
// start value to 45 deg, headings drift slowly around a pursuit course.
std::vector<EngagementState> track_states(int n_engagements, int len, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<EngagementState> v;
  v.reserve(static_cast<std::size_t>(n_engagements) * static_cast<std::size_t>(len));
  for (int e = 0; e < n_engagements; ++e) {
    const double r0 = rng.uniform(20.0, 100.0), r1 = rng.uniform(1.0, 2.0);
    const double th0 = rng.uniform(0.1, 1.3), th1 = kPi / 4;
    double psi = rng.uniform(-kPi, kPi);
    double alpha_t = rng.uniform(-kPi, kPi);
    const double v_t = rng.uniform(0.0, 5.0);
    const double v_p0 = rng.uniform(3.0, 10.0);
    const double dpsi = rng.uniform(-0.01, 0.01);
    const double alpha_t_dot = rng.uniform(-0.05, 0.05);
    const double off0 = rng.uniform(-0.5, 0.5);
    for (int k = 0; k < len; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(len - 1);
      EngagementState s;
      s.r_xy = r0 * std::pow(r1 / r0, f);
      const double th = th0 + (th1 - th0) * f;
      s.r_z = std::min(-1.0, -s.r_xy * std::tan(th));
      s.r_z = std::max(s.r_z, -100.0);
      psi += dpsi + rng.uniform(-0.002, 0.002);
      alpha_t += 0.05 * alpha_t_dot;
      s.psi = wrap_angle(psi);
      s.alpha_t = wrap_angle(alpha_t);
      s.alpha_p = wrap_angle(psi + off0 * (1.0 - f) + rng.uniform(-0.02, 0.02));
      s.gamma = -th * 0.8 + rng.uniform(-0.02, 0.02);
      s.v_p = std::max(1.0, v_p0 * (1.0 - 0.7 * f) + rng.uniform(-0.05, 0.05));
      s.v_t = v_t;
      s.v_t_dot = rng.uniform(-0.1, 0.1);
      s.alpha_t_dot = alpha_t_dot;
      s.alpha_t_ddot = rng.uniform(-0.005, 0.005);
      v.push_back(s);
    }
  }
  return v;
}

// ---------------------------------------------------------------------------------------------------------------
// Statistics.
struct Stats {
  double median = 0, p99 = 0, p01 = 0, min = 0, max = 0, mean = 0;
  std::size_t count = 0;
};

double quantile_sorted(const std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double w = pos - static_cast<double>(lo);
  return v[lo] * (1.0 - w) + v[hi] * w;
}

Stats summarize(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.count = v.size();
  s.median = quantile_sorted(v, 0.5);
  s.p99 = quantile_sorted(v, 0.99);
  s.p01 = quantile_sorted(v, 0.01);
  s.min = v.front();
  s.max = v.back();
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

// ---------------------------------------------------------------------------------------------------------------
struct Options {
  int states = 4096;
  int batch = 256;
  int samples = 4000;
  int calls = 200000;
  int warmup_batches = 200;
  std::uint64_t seed = 20240601;
  int pin_cpu = -1;
  std::string json_path;
  std::string only;
  std::string check_path;  // --check: every case's outputs, one pass over its states, for benchmarks/check_bench.py
};

struct CaseResult {
  std::string name;
  std::string description;
  Stats batch;     // ns per call, from batch means
  Stats call_raw;  // ns per call, individually timed, clock overhead included
  double ok_fraction = 0, stage_switch_fraction = 0, phase2_fraction = 0;
};

// A timed case: `body(i)` on state i, i cycling over the states. Cases are timed in rounds (one batch of every
// case, then the next batch of every case; then chunks of single calls likewise) so that every case sees the same
// machine: on a shared, noisy host a burst of load then hits all cases alike rather than one of them.
class TimedCase {
 public:
  virtual ~TimedCase() = default;
  virtual void warm(int steps) = 0;
  //! ns per call of one batch of `batch` consecutive calls.
  virtual double batch(int batch) = 0;
  //! `count` individually timed calls, ns each, appended to `out`.
  virtual void calls(int count, std::vector<double>& out) = 0;
  //! Start the next timing phase at state 0.
  virtual void rewind() = 0;
};

template <typename Body>
class TimedBody final : public TimedCase {
 public:
  TimedBody(int n_states, Body body) : n_(n_states), body_(std::move(body)) {}
  void warm(int steps) override {
    for (int k = 0; k < steps; ++k) body_(next());
  }
  double batch(int batch) override {
    const Clock::time_point t0 = Clock::now();
    for (int k = 0; k < batch; ++k) body_(next());
    const Clock::time_point t1 = Clock::now();
    return static_cast<double>(ns_between(t0, t1)) / batch;
  }
  void calls(int count, std::vector<double>& out) override {
    for (int c = 0; c < count; ++c) {
      const int i = next();
      const Clock::time_point t0 = Clock::now();
      body_(i);
      const Clock::time_point t1 = Clock::now();
      out.push_back(static_cast<double>(ns_between(t0, t1)));
    }
  }
  void rewind() override { idx_ = 0; }

 private:
  int next() {
    const int i = idx_;
    idx_ = (idx_ + 1 == n_) ? 0 : idx_ + 1;
    return i;
  }
  int n_;
  int idx_ = 0;
  Body body_;
};

template <typename Body>
std::unique_ptr<TimedCase> make_case(int n_states, Body body) {
  return std::make_unique<TimedBody<Body>>(n_states, std::move(body));
}

GuidanceConfig fixed_config() {
  GuidanceConfig c;  // two-phase
  c.tuning = Tuning::Fixed;
  c.gains = Gains{0.015, 0.045, 0.03, 0.0914, 0.1297, 0.0169};         // paper Table 1 (phase 1)
  c.gains_phase2 = Gains{0.2, 0.6, 0.4, 0.3542, 0.1231, 0.2828};       // paper Table 2 (phase 2)
  return c;
}

// One pass over the states without timing: the fraction of Ok steps, of steps that selected gains (a new
// multi-stage stage, counting the first step of an engagement) and of phase-2 steps.
void census(const std::vector<EngagementState>& states, int reset_every, Guidance& g, CaseResult& r) {
  g.reset();
  std::size_t ok = 0, selected = 0, p2 = 0;
  int prev_stage = 0;
  Command out;
  const bool multistage = g.config().tuning == Tuning::MultiStage;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (reset_every > 0 && i % static_cast<std::size_t>(reset_every) == 0) {
      g.reset();
      prev_stage = 0;
    }
    g.step(states[i], out);
    ok += out.status == Result::Ok;
    selected += multistage && out.stage != prev_stage;
    prev_stage = out.stage;
    p2 += out.phase == 2;
  }
  const double n = static_cast<double>(states.size());
  r.ok_fraction = static_cast<double>(ok) / n;
  r.stage_switch_fraction = static_cast<double>(selected) / n;
  r.phase2_fraction = static_cast<double>(p2) / n;
  g.reset();
}

void print_summary_json(std::FILE* f, const char* key, const Stats& s, double subtract = 0.0) {
  std::fprintf(f,
               "\"%s\":{\"median_ns\":%.2f,\"p99_ns\":%.2f,\"p01_ns\":%.2f,\"min_ns\":%.2f,\"max_ns\":%.1f,"
               "\"mean_ns\":%.2f,\"count\":%zu}",
               key, s.median - subtract, s.p99 - subtract, s.p01 - subtract, s.min - subtract, s.max - subtract,
               s.mean - subtract, s.count);
}

void write_json(std::FILE* f, const Options& o, const Stats& overhead, const std::vector<CaseResult>& cases) {
  std::fprintf(f, "{\"bench\":\"bench_step\",\"landguide_version\":\"%s\",\"compiler\":\"%s\",\"build_type\":\"%s\","
               "\"cxx_flags\":\"%s\",\"states\":%d,\"batch\":%d,\"samples\":%d,\"calls\":%d,\"seed\":%llu,"
               "\"pin_cpu\":%d,",
               kVersion, LANDGUIDE_BENCH_COMPILER, LANDGUIDE_BENCH_BUILD_TYPE, LANDGUIDE_BENCH_CXX_FLAGS, o.states,
               o.batch, o.samples, o.calls, static_cast<unsigned long long>(o.seed), o.pin_cpu);
  print_summary_json(f, "clock_overhead", overhead);
  std::fprintf(f, ",\"cases\":{");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseResult& c = cases[i];
    std::fprintf(f, "%s\"%s\":{\"description\":\"%s\",", i ? "," : "", c.name.c_str(), c.description.c_str());
    print_summary_json(f, "batch", c.batch);
    std::fprintf(f, ",");
    print_summary_json(f, "call_raw", c.call_raw);
    std::fprintf(f, ",");
    print_summary_json(f, "call_net", c.call_raw, overhead.median);
    std::fprintf(f, ",\"ok_fraction\":%.4f,\"stage_switch_fraction\":%.4f,\"phase2_fraction\":%.4f}", c.ok_fraction,
                 c.stage_switch_fraction, c.phase2_fraction);
  }
  std::fprintf(f, "},\"sink\":%.6g}\n", static_cast<double>(g_sink));
}

// --check: one untimed pass of a case over its states, each row the state (STATE_FIELDS order) then the outputs.
void check_state(std::FILE* f, const EngagementState& s) {
  std::fprintf(f, "[%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", s.r_xy, s.r_z, s.psi, s.v_p,
               s.alpha_p, s.gamma, s.v_t, s.alpha_t, s.v_t_dot, s.alpha_t_dot, s.alpha_t_ddot);
}

void check_guidance(std::FILE* f, const char* name, const GuidanceConfig& config,
                    const std::vector<EngagementState>& states, int reset_every, bool first) {
  Guidance g{config};
  Command cmd;
  std::fprintf(f, "%s\"%s\":{\"reset_every\":%d,\"rows\":[", first ? "" : ",", name, reset_every);
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (reset_every > 0 && i % static_cast<std::size_t>(reset_every) == 0) g.reset();
    g.step(states[i], cmd);
    std::fprintf(f, "%s", i ? "," : "");
    check_state(f, states[i]);
    std::fprintf(f, ",%d,%.17g,%.17g,%.17g,%d,%d]", static_cast<int>(cmd.status), cmd.v_p_dot, cmd.alpha_p_dot,
                 cmd.gamma_dot, cmd.phase, cmd.stage);
  }
  std::fprintf(f, "]}");
}

[[noreturn]] void usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--states N] [--batch N] [--samples N] [--calls N] [--seed S] [--pin CPU] [--json PATH]\n"
               "          [--only CASE] [--smoke] [--check PATH]\n",
               argv0);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(argv[0]);
      return argv[++i];
    };
    if (!std::strcmp(a, "--help") || !std::strcmp(a, "-h")) {
      std::printf("usage: %s [--states N] [--batch N] [--samples N] [--calls N] [--seed S] [--pin CPU] [--json PATH]"
                  " [--only CASE] [--smoke] [--check PATH]\n"
                  "  defaults: --states 4096 --batch 256 --samples 4000 --calls 200000\n"
                  "  --smoke: --states 512 --batch 64 --samples 3 --calls 1000 (a check that it runs, for CI)\n"
                  "  --check PATH: every case's outputs over its states as JSON (benchmarks/check_bench.py)\n"
                  "  cases: step_default_random step_default_track step_fixed_random step_fixed_track\n"
                  "         evaluate_law_random select_gains_random floor_solve3 floor_lu3 floor_trig\n", argv[0]);
      std::exit(0);
    }
    if (!std::strcmp(a, "--states")) o.states = std::atoi(value());
    else if (!std::strcmp(a, "--batch")) o.batch = std::atoi(value());
    else if (!std::strcmp(a, "--samples")) o.samples = std::atoi(value());
    else if (!std::strcmp(a, "--calls")) o.calls = std::atoi(value());
    else if (!std::strcmp(a, "--seed")) o.seed = std::strtoull(value(), nullptr, 10);
    else if (!std::strcmp(a, "--pin")) o.pin_cpu = std::atoi(value());
    else if (!std::strcmp(a, "--json")) o.json_path = value();
    else if (!std::strcmp(a, "--only")) o.only = value();
    else if (!std::strcmp(a, "--check")) o.check_path = value();
    else if (!std::strcmp(a, "--smoke")) {
      o.states = 512;
      o.batch = 64;
      o.samples = 3;
      o.calls = 1000;
      o.warmup_batches = 2;
    }
    else usage(argv[0]);
  }
  if (o.states < 1 || o.batch < 2 || o.samples < 1 || o.calls < 1 || o.states % o.batch != 0) {
    std::fprintf(stderr, "need states >= 1, batch >= 2, samples >= 1, calls >= 1, states a multiple of batch\n");
    std::exit(2);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
#ifdef __linux__
  if (o.pin_cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(o.pin_cpu), &set);
    if (sched_setaffinity(0, sizeof(set), &set) != 0) std::perror("sched_setaffinity");
  }
#endif

  const std::vector<EngagementState> rnd = random_states(o.states, o.seed);
  const std::vector<EngagementState> trk = track_states(o.states / o.batch, o.batch, o.seed + 1);
  const int n = o.states;
  const int len = o.batch;

  std::vector<CaseResult> cases;
  std::vector<std::unique_ptr<TimedCase>> timed;
  auto want = [&](const char* name) { return o.only.empty() || o.only == name; };

  Guidance g_default{GuidanceConfig{}};
  Guidance g_fixed{fixed_config()};
  Guidance g_default_track{GuidanceConfig{}};
  Guidance g_fixed_track{fixed_config()};
  if (!g_default.ok() || !g_fixed.ok()) {
    std::fprintf(stderr, "invalid config: %s\n", g_default.ok() ? g_fixed.config_check().message
                                                                : g_default.config_check().message);
    return 1;
  }
  double acc = 0.0;  // everything computed is summed here and written to g_sink at the end
  Command cmd;
  LawOutput law_out;

  auto guidance_case = [&](const char* name, const char* desc, Guidance& g, const std::vector<EngagementState>& st,
                           bool track) {
    if (!want(name)) return;
    CaseResult r;
    r.name = name;
    r.description = desc;
    census(st, track ? len : 0, g, r);
    cases.push_back(r);
    const EngagementState* states = st.data();
    Guidance* gp = &g;
    timed.push_back(make_case(n, [gp, states, track, len, &cmd, &acc](int i) {
      if (track && i % len == 0) gp->reset();
      gp->step(states[i], cmd);
      escape(cmd);
      acc += cmd.v_p_dot + cmd.alpha_p_dot + cmd.gamma_dot;
    }));
  };

  guidance_case("step_default_random",
                "Guidance::step, default config (two-phase, multi-stage), independent random states", g_default, rnd,
                false);
  guidance_case("step_default_track",
                "Guidance::step, default config, synthetic approaches (reset per engagement)", g_default_track, trk,
                true);
  guidance_case("step_fixed_random", "Guidance::step, fixed gains (two-phase, Table 1/2), random states", g_fixed,
                rnd, false);
  guidance_case("step_fixed_track", "Guidance::step, fixed gains, synthetic approaches", g_fixed_track, trk, true);

  LawParams law_params;
  law_params.surface = Surface::OnePhase;
  law_params.gains = fixed_config().gains;
  if (want("evaluate_law_random")) {
    CaseResult r;
    r.name = "evaluate_law_random";
    r.description = "evaluate_law, one-phase surface, Table 1 gains, random states";
    std::size_t ok = 0;
    for (const EngagementState& s : rnd) ok += evaluate_law(s, law_params, law_out) == Result::Ok;
    r.ok_fraction = static_cast<double>(ok) / static_cast<double>(rnd.size());
    cases.push_back(r);
    const EngagementState* states = rnd.data();
    const LawParams* pp = &law_params;
    timed.push_back(make_case(n, [states, pp, &law_out, &acc](int i) {
      evaluate_law(states[i], *pp, law_out);
      escape(law_out);
      acc += law_out.u(0) + law_out.u(1) + law_out.u(2);
    }));
  }
  LawParams p1 = law_params;
  p1.surface = Surface::Phase1;
  const GainFactors factors;
  if (want("select_gains_random")) {
    CaseResult r;
    r.name = "select_gains_random";
    r.description = "select_gains alone (the extra work of a stage switch), phase-1 surface, random states";
    r.ok_fraction = 1.0;
    cases.push_back(r);
    const EngagementState* states = rnd.data();
    const LawParams* pp = &p1;
    const GainFactors* fp = &factors;
    timed.push_back(make_case(n, [states, pp, fp, &acc](int i) {
      Gains gg = select_gains(states[i], *pp, *fp, 3.0);
      escape(gg);
      acc += gg.k_1 + gg.k_2 + gg.k_3;
    }));
  }
  // The landing controller: the inputs of one recorded landing, replayed (the controller is deterministic, so each
  // replay retraces the recording).
  struct LandingInputs {
    std::vector<UavMeasurement> uav;
    std::vector<char> has_fix;
    std::vector<TargetFix> fix;
  };
  LandingInputs landing;
  LandingController engaged;
  {
    LandingController lc;
    TargetFix f;
    f.north_m = 20.0;
    f.has_velocity = true;
    f.vel_north_mps = 3.0;
    f.has_heading = true;
    lc.add_fix(f);
    Eigen::Vector3d pos(0.0, 0.0, -15.0), vel = Eigen::Vector3d::Zero();
    UavMeasurement m{0.0, pos, vel, 0.0};
    lc.engage(m);
    engaged = lc;
    LandingOutput out;
    const double dt = 1.0 / 60.0;
    for (int k = 1; k < 60 * 200 && lc.state() != LandingState::Done && lc.state() != LandingState::Aborted; ++k) {
      m = UavMeasurement{k * dt, pos, vel, 0.0};
      f.received_s = m.t_s;
      f.north_m = 20.0 + 3.0 * m.t_s;
      const bool fix_now = k % 12 == 0;
      if (fix_now) lc.add_fix(f);
      landing.uav.push_back(m);
      landing.has_fix.push_back(fix_now ? 1 : 0);
      landing.fix.push_back(f);
      lc.step(m, out);
      const bool brake = out.kind == SetpointKind::Brake;
      const Eigen::Vector3d vel_sp = brake ? Eigen::Vector3d(0.5 * (out.pos_ned - pos)) : out.vel_ned;
      const Eigen::Vector3d uav_acc = (brake ? Eigen::Vector3d::Zero() : out.acc_ned) + (vel_sp - vel) / 0.4;
      pos += vel * dt + 0.5 * uav_acc * dt * dt;
      vel += uav_acc * dt;
    }
  }
  if (want("controller_landing")) {
    CaseResult r;
    r.name = "controller_landing";
    r.description = "LandingController::step (+ add_fix), the inputs of a recorded landing replayed";
    r.ok_fraction = 1.0;
    cases.push_back(r);
    const std::size_t length = landing.uav.size();
    auto controller = std::make_shared<LandingController>(engaged);
    auto k = std::make_shared<std::size_t>(0);
    auto out = std::make_shared<LandingOutput>();
    const LandingInputs* in = &landing;
    const LandingController* start = &engaged;
    timed.push_back(make_case(n, [controller, k, out, in, start, length, &acc](int) {
      const std::size_t i = (*k)++ % length;
      if (i == 0) *controller = *start;
      if (in->has_fix[i]) controller->add_fix(in->fix[i]);
      controller->step(in->uav[i], *out);
      escape(*out);
      acc += out->vel_ned.x();
    }));
  }

  // Floors: what one law evaluation cannot do without, timed alone on the same states.
  //   floor_solve3  the 3x3 solve the law does (solve_command: cofactor inverse, rcond, A^-1 B), on each state's
  //                 A and B (Eqs. matrixformA-B, computed before timing);
  //   floor_lu3     Eigen's PartialPivLU solve of the same systems, for comparison (the textbook 3x3 solve);
  //   floor_trig    the transcendental functions a law evaluation computes: sin and cos of alpha_p - psi,
  //                 alpha_t - psi and gamma, atan2 and hypot for theta and R, and the three odd powers
  //                 |S_i|^(n/m) of Eq. (matrixformB) (std::pow on |S_i| of magnitudes like the law's).
  std::vector<Eigen::Matrix3d> sys_a(rnd.size());
  std::vector<Eigen::Vector3d> sys_b(rnd.size());
  for (std::size_t i = 0; i < rnd.size(); ++i) {
    const Kinematics kin = kinematics(rnd[i]);
    matrices(rnd[i], kin, law_params, sliding_variables(rnd[i], kin, law_params), sys_a[i], sys_b[i]);
  }
  const double rcond_min = law_params.guards.rcond_min;
  auto floor_case = [&](const char* name, const char* desc, auto body) {
    if (!want(name)) return;
    CaseResult r;
    r.name = name;
    r.description = desc;
    r.ok_fraction = 1.0;
    cases.push_back(r);
    timed.push_back(make_case(n, body));
  };
  floor_case("floor_solve3", "the law's 3x3 solve alone (solve_command on each state's A, B)",
             [&sys_a, &sys_b, rcond_min, &acc](int i) {
               Eigen::Vector3d u;
               const auto k = static_cast<std::size_t>(i);
               solve_command(sys_a[k], sys_b[k], rcond_min, u);
               escape(u);
               acc += u(0) + u(1) + u(2);
             });
  floor_case("floor_lu3", "Eigen PartialPivLU 3x3 solve of the same systems (comparison)",
             [&sys_a, &sys_b, &acc](int i) {
               const auto k = static_cast<std::size_t>(i);
               Eigen::Vector3d u = sys_a[k].partialPivLu().solve(sys_b[k]);
               escape(u);
               acc += u(0) + u(1) + u(2);
             });
  const EngagementState* rnd_states = rnd.data();
  floor_case("floor_trig", "the law's transcendental calls alone: 3 sin+cos, atan2, hypot, 3 pow",
             [rnd_states, &acc](int i) {
               const EngagementState& s = rnd_states[i];
               const double a = s.alpha_p - s.psi, b = s.alpha_t - s.psi;
               double sum = std::cos(a) + std::sin(a) + std::cos(b) + std::sin(b) + std::cos(s.gamma) +
                            std::sin(s.gamma);
               sum += std::atan2(-s.r_z, s.r_xy) + std::hypot(s.r_xy, s.r_z);
               sum += std::pow(s.r_xy, 0.6) + std::pow(-s.r_z, 0.6) + std::pow(s.v_p, 0.6);
               escape(sum);
               acc += sum;
             });

  // The clock's own cost: the same pair of reads around nothing.
  std::unique_ptr<TimedCase> empty = make_case(n, [](int) {});

  if (!o.check_path.empty()) {
    std::FILE* f = std::fopen(o.check_path.c_str(), "w");
    if (!f) {
      std::perror(o.check_path.c_str());
      return 1;
    }
    std::fprintf(f, "{\"cases\":{");
    check_guidance(f, "step_default_random", GuidanceConfig{}, rnd, 0, true);
    check_guidance(f, "step_default_track", GuidanceConfig{}, trk, len, false);
    check_guidance(f, "step_fixed_random", fixed_config(), rnd, 0, false);
    check_guidance(f, "step_fixed_track", fixed_config(), trk, len, false);
    std::fprintf(f, ",\"evaluate_law_random\":{\"rows\":[");
    for (std::size_t i = 0; i < rnd.size(); ++i) {
      const Result r = evaluate_law(rnd[i], law_params, law_out);
      std::fprintf(f, "%s", i ? "," : "");
      check_state(f, rnd[i]);
      std::fprintf(f, ",%d,%.17g,%.17g,%.17g]", static_cast<int>(r), law_out.u(0), law_out.u(1), law_out.u(2));
    }
    std::fprintf(f, "]},\"select_gains_random\":{\"rows\":[");
    for (std::size_t i = 0; i < rnd.size(); ++i) {
      const Gains gg = select_gains(rnd[i], p1, factors, 3.0);
      std::fprintf(f, "%s", i ? "," : "");
      check_state(f, rnd[i]);
      std::fprintf(f, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g]", gg.k_a, gg.k_b, gg.k_c, gg.k_1, gg.k_2, gg.k_3);
    }
    std::fprintf(f, "]}}}\n");
    std::fclose(f);
  }

  // Warm-up, then the batches in rounds.
  for (auto& t : timed) t->warm(o.warmup_batches * o.batch);
  std::vector<std::vector<double>> batch_ns(timed.size()), call_ns(timed.size());
  for (auto& v : batch_ns) v.reserve(static_cast<std::size_t>(o.samples));
  for (auto& t : timed) t->rewind();
  for (int s = 0; s < o.samples; ++s)
    for (std::size_t c = 0; c < timed.size(); ++c) batch_ns[c].push_back(timed[c]->batch(o.batch));

  // Single calls in rounds of `chunk`, the empty case (clock overhead) among them.
  std::vector<double> overhead_ns;
  overhead_ns.reserve(static_cast<std::size_t>(o.calls));
  for (auto& v : call_ns) v.reserve(static_cast<std::size_t>(o.calls));
  for (auto& t : timed) t->rewind();
  const int chunk = 1000;
  for (int done = 0; done < o.calls; done += chunk) {
    const int count = std::min(chunk, o.calls - done);
    empty->calls(count, overhead_ns);
    for (std::size_t c = 0; c < timed.size(); ++c) timed[c]->calls(count, call_ns[c]);
  }
  const Stats overhead = summarize(std::move(overhead_ns));
  for (std::size_t c = 0; c < timed.size(); ++c) {
    cases[c].batch = summarize(std::move(batch_ns[c]));
    cases[c].call_raw = summarize(std::move(call_ns[c]));
  }
  g_sink = g_sink + acc;

  // Human-readable table.
  std::fprintf(stderr, "bench_step: landguide %s, %s, %s [%s], %d states, batches of %d x %d, %d single calls\n",
               kVersion, LANDGUIDE_BENCH_COMPILER, LANDGUIDE_BENCH_BUILD_TYPE, LANDGUIDE_BENCH_CXX_FLAGS, o.states,
               o.samples, o.batch, o.calls);
  std::fprintf(stderr, "clock overhead (steady_clock::now() pair): median %.1f ns, p99 %.1f ns\n", overhead.median,
               overhead.p99);
  std::fprintf(stderr, "%-22s %10s %10s %10s | %10s %10s %10s | %6s %6s %6s\n", "case (ns per call)", "batch med",
               "batch p99", "batch min", "call med", "call p99", "net p99", "ok", "retune", "ph2");
  for (const CaseResult& c : cases) {
    std::fprintf(stderr, "%-22s %10.1f %10.1f %10.1f | %10.1f %10.1f %10.1f | %6.3f %6.3f %6.3f\n", c.name.c_str(),
                 c.batch.median, c.batch.p99, c.batch.min, c.call_raw.median, c.call_raw.p99,
                 c.call_raw.p99 - overhead.median, c.ok_fraction, c.stage_switch_fraction, c.phase2_fraction);
  }

  write_json(stdout, o, overhead, cases);
  std::fflush(stdout);
  if (!o.json_path.empty()) {
    std::FILE* f = std::fopen(o.json_path.c_str(), "w");
    if (!f) {
      std::perror(o.json_path.c_str());
      return 1;
    }
    write_json(f, o, overhead, cases);
    std::fclose(f);
  }
  return 0;
}
