#include "landguide/params.hpp"

#include <cmath>
#include <cstdio>

#include "config_checker.hpp"

namespace landguide {

namespace detail {

bool in_range(const ParamRange& r, double v) noexcept {
  if (std::isnan(v)) return false;
  if (std::isinf(v)) return r.infinite_ok && v > 0.0;
  const bool above = r.min_open ? v > r.min : v >= r.min;
  const bool below = r.max_open ? v < r.max : v <= r.max;
  return above && below;
}

}  // namespace detail

const char* describe_range(const ParamRange& r, const char* unit, char* out, int size, bool integer) noexcept {
  if (out == nullptr || size <= 0) return "";
  const auto n = static_cast<std::size_t>(size);
  const bool has_unit = unit != nullptr && unit[0] != '\0';
  const bool low = std::isfinite(r.min), high = std::isfinite(r.max);
  if (r.infinite_ok) {
    std::snprintf(out, n, "%s %g%s%s (inf: none)", r.min_open ? ">" : ">=", r.min, has_unit ? " " : "",
                  has_unit ? unit : "");
  } else if (low && high) {
    if (r.text != nullptr) {
      std::snprintf(out, n, "within %s%s%s", r.text, has_unit ? " " : "", has_unit ? unit : "");
    } else {
      std::snprintf(out, n, "within %c%g, %g%c%s%s", r.min_open ? '(' : '[', r.min, r.max, r.max_open ? ')' : ']',
                    has_unit ? " " : "", has_unit ? unit : "");
    }
  } else if (low && r.min == 0.0 && r.min_open) {
    std::snprintf(out, n, "positive and finite");
  } else if (low) {
    std::snprintf(out, n, "%s%s %g%s%s", integer ? "" : "finite and ", r.min_open ? ">" : ">=", r.min,
                  has_unit ? " " : "", has_unit ? unit : "");
  } else if (high) {
    std::snprintf(out, n, "finite and %s %g%s%s", r.max_open ? "<" : "<=", r.max, has_unit ? " " : "",
                  has_unit ? unit : "");
  } else {
    std::snprintf(out, n, "finite");
  }
  return out;
}

}  // namespace landguide
