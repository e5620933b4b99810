// landguide — internal: the validation every config check uses (not installed). A config's parameters are checked
// against their table's ranges (params()); what a table cannot say (one field against another, a rule of the
// paper's) is written beside it in the config's validate function.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "landguide/params.hpp"

namespace landguide {
namespace detail {

//! True when value lies in range (a non-finite value only as the +inf an infinite_ok range allows).
bool in_range(const ParamRange& range, double value) noexcept;

// Writes the first failure into a ConfigCheck; later failures are ignored (validation names the first field).
class Checker {
 public:
  explicit Checker(ConfigCheck& check) : check_(check) {}

  bool failed() const { return check_.code != Result::Ok; }

  // A failure of field (its dotted name within the config); the message begins with the field.
  template <typename... Args>
  void fail(const char* field, const char* format, Args... args) {
    if (failed()) return;
    check_.code = Result::ErrorInvalidConfig;
    std::snprintf(check_.field, sizeof(check_.field), "%s", field);
    std::snprintf(check_.message, sizeof(check_.message), format, args...);
  }

  // Every parameter of T's table against its range, in the table's order; unused (a name, or null) is one the
  // config's other choices leave unread, and is not checked.
  template <typename T>
  void params(const T& config, const char* unused = nullptr) {
    unused_ = unused;
    params_of(config, std::make_index_sequence<static_cast<std::size_t>(ParamTableOf<T>::table.param_count)>{});
    unused_ = nullptr;
  }

  // A sub-config's check, its field and message dotted under the sub-config's name ("final_approach.shape").
  void nested(const char* prefix, const ConfigCheck& sub) {
    if (failed() || sub.code == Result::Ok) return;
    check_.code = sub.code;
    dotted(check_.field, sizeof(check_.field), prefix, sub.field);
    dotted(check_.message, sizeof(check_.message), prefix, sub.message);
  }

 private:
  // "a.b" into out (truncated to size, terminated).
  static void dotted(char* out, std::size_t size, const char* a, const char* b) {
    std::size_t i = 0;
    for (; *a != '\0' && i + 1 < size; ++a) out[i++] = *a;
    if (i + 1 < size) out[i++] = '.';
    for (; *b != '\0' && i + 1 < size; ++b) out[i++] = *b;
    out[i] = '\0';
  }

  template <typename T, std::size_t... I>
  void params_of(const T& config, std::index_sequence<I...>) {
    (value(ParamTableOf<T>::table.params[I], config.*std::get<I>(ParamTableOf<T>::members)), ...);
  }

  bool skipped(const Param& p) const { return unused_ != nullptr && std::strcmp(p.name, unused_) == 0; }

  void value(const Param& p, double v) {
    if (skipped(p) || in_range(p.range, v)) return;
    char range[96];
    fail(p.name, "%s must be %s, got %g", p.name, describe_range(p.range, p.unit, range, sizeof(range)), v);
  }

  void value(const Param& p, int v) {
    if (skipped(p) || in_range(p.range, static_cast<double>(v))) return;
    char range[96];
    fail(p.name, "%s must be an integer %s, got %d", p.name,
         describe_range(p.range, p.unit, range, sizeof(range), true), v);
  }

  void value(const Param&, bool) {}

  template <typename E, typename = std::enable_if_t<std::is_enum_v<E>>>
  void value(const Param& p, E v) {
    if (choice_row(v) != nullptr) return;
    char names[128] = {};
    for (int i = 0, at = 0; i < p.choice_count && at < static_cast<int>(sizeof(names)); ++i) {
      at += std::snprintf(names + at, sizeof(names) - static_cast<std::size_t>(at), "%s%s (%d)", i ? ", " : "",
                          p.choices[i].name, p.choices[i].value);
    }
    fail(p.name, "%s must be one of %s, got %d", p.name, names, static_cast<int>(v));
  }

  ConfigCheck& check_;
  const char* unused_ = nullptr;
};

// A config's parameters alone against their ranges (the configs with no rule of their own: limits, guards, ...).
template <typename T>
ConfigCheck check_params(const T& config) {
  ConfigCheck check;
  Checker v(check);
  v.params(config);
  return check;
}

}  // namespace detail
}  // namespace landguide
