// Guidance::step and evaluate_law allocate nothing (guidance.hpp, law.hpp).
//
// Three witnesses, counted only around the measured region:
//  * a counting replacement of every global operator new: sees the whole program, the core included;
//  * on Linux, the C allocators wrapped at link time (-Wl,--wrap, see CMakeLists.txt): Eigen's heap goes through
//    malloc, not operator new, and the wrap catches it in the core's own objects too;
//  * Eigen's EIGEN_RUNTIME_NO_MALLOC check with set_is_malloc_allowed(false), its eigen_assert redirected to a
//    counter so that it also acts in Release builds. It covers the Eigen code compiled here (this file and the
//    core's inline Eigen code instantiated here); the core's translation units are compiled without it.
// Its own executable: the replacement operator new and the wraps are global.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_news{0};             // operator new calls
std::atomic<long> g_c_allocations{0};    // malloc, calloc, realloc, aligned_alloc, posix_memalign calls
std::atomic<long> g_eigen_violations{0}; // Eigen heap allocations while forbidden
}  // namespace
void lgtest_eigen_violation() noexcept { g_eigen_violations.fetch_add(1); }
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) ((x) ? static_cast<void>(0) : lgtest_eigen_violation())
#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "landguide/landguide.hpp"
#include "test_support.hpp"

#ifdef LANDGUIDE_TEST_WRAP_MALLOC
extern "C" {
void* __real_malloc(std::size_t size);
void* __real_calloc(std::size_t count, std::size_t size);
void* __real_realloc(void* p, std::size_t size);
void* __real_aligned_alloc(std::size_t align, std::size_t size);
int __real_posix_memalign(void** p, std::size_t align, std::size_t size);
void* __wrap_malloc(std::size_t size) {
  g_c_allocations.fetch_add(1);
  return __real_malloc(size);
}
void* __wrap_calloc(std::size_t count, std::size_t size) {
  g_c_allocations.fetch_add(1);
  return __real_calloc(count, size);
}
void* __wrap_realloc(void* p, std::size_t size) {
  g_c_allocations.fetch_add(1);
  return __real_realloc(p, size);
}
void* __wrap_aligned_alloc(std::size_t align, std::size_t size) {
  g_c_allocations.fetch_add(1);
  return __real_aligned_alloc(align, size);
}
int __wrap_posix_memalign(void** p, std::size_t align, std::size_t size) {
  g_c_allocations.fetch_add(1);
  return __real_posix_memalign(p, align, size);
}
}
#define LGTEST_MALLOC __real_malloc
#define LGTEST_POSIX_MEMALIGN __real_posix_memalign
#else
#define LGTEST_MALLOC std::malloc
#define LGTEST_POSIX_MEMALIGN posix_memalign
#endif

namespace {
void* counted_new(std::size_t size, std::size_t align) noexcept {
  g_news.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  if (align <= alignof(std::max_align_t)) return LGTEST_MALLOC(size);
  void* p = nullptr;
  return LGTEST_POSIX_MEMALIGN(&p, align, size) == 0 ? p : nullptr;
}
void* counted_new_or_throw(std::size_t size, std::size_t align) {
  void* p = counted_new(size, align);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
constexpr std::size_t kDefault = alignof(std::max_align_t);
}  // namespace

// The replaceable allocation functions ([new.delete]): plain, array, nothrow and aligned forms.
void* operator new(std::size_t n) { return counted_new_or_throw(n, kDefault); }
void* operator new[](std::size_t n) { return counted_new_or_throw(n, kDefault); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_new(n, kDefault); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_new(n, kDefault); }
void* operator new(std::size_t n, std::align_val_t a) { return counted_new_or_throw(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) {
  return counted_new_or_throw(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_new(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_new(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace lg = landguide;

namespace {
void* volatile g_sink = nullptr;  // keeps the probe allocations observable
struct alignas(64) OverAligned {
  double x[8];
};
}  // namespace

// Each witness sees what it must (else the main test could not fail).
TEST(NoAlloc, CounterSeesEveryFormOfNew) {
  const long before = g_news.load();
  g_sink = ::operator new(16);
  ::operator delete(g_sink);
  g_sink = ::operator new[](16);
  ::operator delete[](g_sink);
  g_sink = ::operator new(16, std::nothrow);
  ::operator delete(g_sink);
  g_sink = ::operator new(64, std::align_val_t{64});
  ::operator delete(g_sink, std::align_val_t{64});
  OverAligned* o = new OverAligned();
  g_sink = o;
  delete o;
  std::vector<double> v(100);
  g_sink = v.data();
  EXPECT_EQ(g_news.load() - before, 6);
}

#ifdef LANDGUIDE_TEST_WRAP_MALLOC
TEST(NoAlloc, CounterSeesCAllocations) {
  const long before = g_c_allocations.load();
  g_sink = std::malloc(8);
  g_sink = std::realloc(g_sink, 64);
  std::free(g_sink);
  g_sink = std::calloc(4, 8);
  std::free(g_sink);
  EXPECT_EQ(g_c_allocations.load() - before, 3);
}
#endif

TEST(NoAlloc, EigenWitnessSeesDynamicAllocations) {
  const long before = g_eigen_violations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  {
    Eigen::VectorXd v(16);
    g_sink = v.data();
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_eigen_violations.load() - before, 1);
}

TEST(NoAlloc, StepAndEvaluateLawAllocateNothing) {
  // 10,000 states, prepared before the measured region: a fifth of them refused for each kind of reason.
  const double inf = std::numeric_limits<double>::infinity();
  std::mt19937_64 rng(11);
  std::vector<lg::EngagementState> states;
  for (int k = 0; k < 10000; ++k) {
    lg::EngagementState s = lgtest::random_state(rng);
    const auto& field = lgtest::kStateFields[static_cast<std::size_t>(k) % 11];
    switch (k % 10) {
      case 1: s.*field.member = std::numeric_limits<double>::quiet_NaN(); break;
      case 2: s.*field.member = (k % 4 == 0) ? inf : -inf; break;
      case 3: s.v_p = 0.0; break;
      case 4: s.gamma = lg::kPi / 2; break;
      case 5: s.r_xy = 1e-4; break;
      case 6: s.*field.member = 1e300; break;
      case 7: s.v_t = -1.0; break;
      default: break;
    }
    states.push_back(s);
  }
  lg::GuidanceConfig configs[4] = {lgtest::fixed_config(lg::Scheme::OnePhase),
                                   lgtest::fixed_config(lg::Scheme::TwoPhase), lg::GuidanceConfig{},
                                   lg::GuidanceConfig{}};
  configs[2].scheme = lg::Scheme::OnePhase;
  lg::GuidanceConfig bad_config;
  bad_config.n = 4;
  const lg::LawParams params[3] = {lgtest::table1_params(lg::Surface::OnePhase),
                                   lgtest::table1_params(lg::Surface::Phase1),
                                   lgtest::table1_params(lg::Surface::Phase2)};
  int by_code[16] = {};
  bool all_finite = true;

  const long news = g_news.load(), c_allocations = g_c_allocations.load(), violations = g_eigen_violations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  {
    lg::Guidance guidance[4] = {lg::Guidance(configs[0]), lg::Guidance(configs[1]), lg::Guidance(configs[2]),
                                lg::Guidance(configs[3])};
    lg::Guidance refusing(bad_config);
    lg::Command cmd;
    lg::LawOutput law;
    for (std::size_t k = 0; k < states.size(); ++k) {
      if (k % 2500 == 0)
        for (auto& g : guidance) g.reset();
      for (auto& g : guidance) {
        const lg::Result r = g.step(states[k], cmd);
        ++by_code[-static_cast<int>(r)];
        all_finite = all_finite && std::isfinite(cmd.v_p_dot + cmd.alpha_p_dot + cmd.gamma_dot);
      }
      ++by_code[-static_cast<int>(refusing.step(states[k], cmd))];
      const lg::Result r = lg::evaluate_law(states[k], params[k % 3], law);
      ++by_code[-static_cast<int>(r)];
      all_finite = all_finite && law.u.allFinite();
    }
    (void)lg::validate_config(bad_config);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  const long news_after = g_news.load(), c_after = g_c_allocations.load(), violations_after = g_eigen_violations.load();

  EXPECT_EQ(news_after - news, 0) << "operator new was called";
  EXPECT_EQ(c_after - c_allocations, 0) << "malloc & co. were called";
  EXPECT_EQ(violations_after - violations, 0) << "Eigen allocated on the heap";
  EXPECT_TRUE(all_finite);
  // Every path ran: success and each refusal.
  for (lg::Result r : {lg::Result::Ok, lg::Result::ErrorNonFiniteInput, lg::Result::ErrorInvalidState,
                       lg::Result::ErrorRangeTooSmall, lg::Result::ErrorSpeedTooSmall,
                       lg::Result::ErrorFlightPathVertical, lg::Result::ErrorInvalidConfig}) {
    EXPECT_GT(by_code[-static_cast<int>(r)], 0) << lg::result_name(r);
  }
}

// The simulator reserves its record and switch-time list in the constructor; stepping it allocates nothing.
TEST(NoAlloc, SimulatorStepAllocatesNothingAfterConstruction) {
  lg::SimConfig config;  // the paper's Section IV start
  config.initial.r_xy0_m = 20.0;
  config.initial.r_z0_m = -20.0;
  config.initial.psi0_rad = 0.0;
  config.initial.alpha_p0_rad = lg::kPi;  // Table 3: flying away, the turn-around, stages and the phase switch
  config.target.kind = lg::MotionKind::SinusoidalTurn;
  config.target.speed_mps = 3.0;
  config.target.amplitude_rads = lg::kPi / 6;
  config.target.omega_rads = lg::kPi / 4;
  config.t_max_s = 120.0;
  lg::Simulator sim(config);
  ASSERT_EQ(sim.check().code, lg::Result::Ok);
  const long news = g_news.load(), c_allocations = g_c_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  while (sim.step() == lg::StopReason::Running) {
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_news.load(), news);
  EXPECT_EQ(g_c_allocations.load(), c_allocations);
  EXPECT_EQ(sim.summary().reason, lg::StopReason::Touchdown);
  EXPECT_GE(sim.summary().stage_switch_times_s.size(), 2u);
  EXPECT_GT(sim.samples().size(), 100u);
}

TEST(NoAlloc, TargetEstimatorAllocatesNothing) {
  // Fixes of every kind, prepared before the measured region: full, position only, late, glitched, non-finite,
  // out of order, after a gap; and the estimate between them.
  std::vector<lg::TargetFix> fixes;
  for (int k = 0; k < 2000; ++k) {
    lg::TargetFix f;
    f.received_s = 0.2 * k + (k > 1500 ? 30.0 : 0.0);
    const double heading = 0.01 * k;  // a circle: 3 m/s, 0.05 rad/s, radius 60 m
    f.north_m = 60.0 * std::sin(heading) + (k % 97 == 5 ? 40.0 : 0.0);
    f.east_m = 60.0 * (1.0 - std::cos(heading));
    f.has_velocity = k % 3 != 0;
    f.vel_north_mps = 3.0 * std::cos(heading);
    f.vel_east_mps = 3.0 * std::sin(heading);
    f.has_heading = k % 2 == 0;
    f.heading_rad = heading;
    f.has_age = k % 5 == 0;
    f.age_s = 0.1;
    if (k % 211 == 7) f.north_m = std::numeric_limits<double>::quiet_NaN();
    if (k % 173 == 9) f.received_s -= 5.0;
    fixes.push_back(f);
  }
  lg::TargetEstimator estimator;
  lg::TargetEstimate estimate;
  const long news = g_news.load(), c_allocations = g_c_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  int used = 0;
  for (const lg::TargetFix& f : fixes) {
    used += static_cast<int>(estimator.update(f)) >= 0 ? 1 : 0;
    if (estimator.at(f.received_s + 0.05, estimate) == lg::Result::Ok) g_sink = &estimate;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_news.load(), news);
  EXPECT_EQ(g_c_allocations.load(), c_allocations);
  EXPECT_GT(used, 1900);
  EXPECT_EQ(estimator.gap_restarts(), 1);
  EXPECT_GT(estimator.gated(), 10);
}

TEST(NoAlloc, FinalApproachFinishGoAroundAndXiAllocateNothing) {
  lg::FinalApproachConfig c;
  c.hold_m = 0.6;  // the hold gate too
  lg::FinalApproach final_approach(c);
  lg::TargetEstimate deck;
  deck.v_t = 3.0;
  deck.alpha_t_dot = 0.1;
  lg::LineSetpoint line;
  const long news = g_news.load(), c_allocations = g_c_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  Eigen::Vector3d uav(-3.0, 0.5, -3.0), uav_vel(3.0, 0.0, 0.0);
  ASSERT_EQ(final_approach.start(deck, uav, uav_vel), lg::Result::Ok);
  for (int k = 0; k < 3000 && final_approach.s() > final_approach.s_box(); ++k) {
    ASSERT_EQ(final_approach.step(deck, uav, uav_vel, 1.0 / 60.0, line), lg::Result::Ok);
    uav = line.pos_ned + Eigen::Vector3d(0.0, 0.03, 0.0);  // off the line: the hold gate acts
    g_sink = &line;
  }
  lg::Finish finish;
  lg::DeckSetpoint sp;
  ASSERT_EQ(finish.start(deck, uav), lg::Result::Ok);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(finish.step(deck, 1.0 / 60.0, sp), lg::Result::Ok);
  bool reached = false;
  Eigen::Vector3d vel;
  ASSERT_EQ(lg::go_around_step(lg::GoAroundConfig{}, deck, uav, reached, vel), lg::Result::Ok);
  lg::XiPredictor xi;
  double xi_rad = 0.0;
  for (int k = 0; k < 3000; ++k) ASSERT_EQ(xi.update(k / 60.0, 0.01 * k, 40.0, -2.0, 1 / 60.0, xi_rad), lg::Result::Ok);
  g_sink = &sp;
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_news.load(), news);
  EXPECT_EQ(g_c_allocations.load(), c_allocations);
}

TEST(NoAlloc, LandingControllerAllocatesNothing) {
  // A whole landing on a straight deck with a follower that flies each setpoint at once: fixes, engage, every state
  // to Done.
  lg::LandingController controller;
  lg::TargetFix fix;
  fix.north_m = 20.0;
  fix.has_velocity = true;
  fix.vel_north_mps = 2.0;
  lg::LandingOutput out;
  const long news = g_news.load(), c_allocations = g_c_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  ASSERT_EQ(controller.add_fix(fix), lg::FixVerdict::Started);
  lg::UavMeasurement m{0.0, Eigen::Vector3d(0.0, 0.0, -15.0), Eigen::Vector3d::Zero(), 0.0};
  ASSERT_EQ(controller.engage(m), lg::Result::Ok);
  for (int k = 1; k < 60 * 200 && controller.state() != lg::LandingState::Done; ++k) {
    m.t_s = k / 60.0;
    if (k % 12 == 0) {
      fix.received_s = m.t_s;
      fix.north_m = 20.0 + 2.0 * m.t_s;
      controller.add_fix(fix);
    }
    ASSERT_EQ(controller.step(m, out), lg::Result::Ok);
    const Eigen::Vector3d vel = out.kind == lg::SetpointKind::Brake ? Eigen::Vector3d::Zero() : out.vel_ned;
    m.pos_ned += vel / 60.0;
    m.vel_ned = vel;
    g_sink = &out;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_news.load(), news);
  EXPECT_EQ(g_c_allocations.load(), c_allocations);
  EXPECT_EQ(controller.state(), lg::LandingState::Done);
}

TEST(NoAlloc, LandingSimRunAllocatesNothing) {
  // A whole closed-loop landing: the controller, the autopilot model, the vehicle, the noise (constructed outside
  // the measured region, as a campaign's worker would).
  lg::LandingSimConfig config;
  config.target.kind = lg::MotionKind::ConstantTurn;
  config.target.speed_mps = 3.0;
  config.target.turn_rate_rads = 0.03;
  lg::LandingSim sim(config);
  ASSERT_TRUE(sim.ok());
  const long news = g_news.load(), c_allocations = g_c_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  const lg::LandingSimStop stop = sim.run();
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_news.load(), news);
  EXPECT_EQ(g_c_allocations.load(), c_allocations);
  EXPECT_EQ(stop, lg::LandingSimStop::Landed);
}
