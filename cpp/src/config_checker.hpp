// landguide — internal: the validation helper every config check uses (not installed).
#pragma once

#include <cmath>
#include <cstdio>

#include "landguide/guidance.hpp"

namespace landguide {
namespace detail {

// Writes the first failure into a ConfigCheck; later failures are ignored (validation names the first field).
class Checker {
 public:
  explicit Checker(ConfigCheck& check) : check_(check) {}

  bool failed() const { return check_.code != Result::Ok; }

  template <typename... Args>
  void fail(const char* field, const char* format, Args... args) {
    if (failed()) return;
    check_.code = Result::ErrorInvalidConfig;
    check_.field = field;
    std::snprintf(check_.message, sizeof(check_.message), format, args...);
  }

  void positive(const char* field, double value) {
    if (!(std::isfinite(value) && value > 0.0)) fail(field, "%s must be positive and finite, got %g", field, value);
  }

  void non_negative(const char* field, double value) {
    if (!(std::isfinite(value) && value >= 0.0)) fail(field, "%s must be finite and >= 0, got %g", field, value);
  }

  // A sub-config's check: the field is the sub-config's name (a literal: ConfigCheck keeps the pointer), the message
  // dotted under it ("final_approach.shape must be ...": a sub-config's message begins with its own field).
  void nested(const char* prefix, const ConfigCheck& sub) {
    if (sub.code != Result::Ok) fail(prefix, "%s.%.150s", prefix, sub.message);
  }

  void finite(const char* field, double value) {
    if (!std::isfinite(value)) fail(field, "%s must be finite, got %g", field, value);
  }

  void open_interval(const char* field, double value, double lo, double hi, const char* range) {
    if (!(std::isfinite(value) && value > lo && value < hi)) fail(field, "%s must be in %s, got %g", field, range, value);
  }

  void above_one(const char* field, double value) {
    if (!(std::isfinite(value) && value > 1.0)) {
      fail(field, "%s must be finite and greater than 1 (Section III-D: k_b > k_a, k_c > k_a), got %g", field, value);
    }
  }

  // The six gains of a fixed-gain set, with the paper's criteria k_b > k_a and k_c > k_a (Section III-D).
  void gains(const Gains& g, const char* const (&names)[6]) {
    positive(names[0], g.k_a);
    positive(names[1], g.k_b);
    positive(names[2], g.k_c);
    positive(names[3], g.k_1);
    positive(names[4], g.k_2);
    positive(names[5], g.k_3);
    if (!failed() && !(g.k_b > g.k_a)) {
      fail(names[1], "%s must exceed %s (Section III-D: theta converges only if k_b > k_a), got k_b=%g, k_a=%g",
           names[1], names[0], g.k_b, g.k_a);
    }
    if (!failed() && !(g.k_c > g.k_a)) {
      fail(names[2], "%s must exceed %s (Section III-D: k_c > k_a), got k_c=%g, k_a=%g", names[2], names[0], g.k_c,
           g.k_a);
    }
  }

 private:
  ConfigCheck& check_;
};

}  // namespace detail
}  // namespace landguide
