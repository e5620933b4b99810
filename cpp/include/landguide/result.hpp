// landguide — result codes. Errors are values: 0 is success, negative values are errors.
#pragma once

namespace landguide {

//! Result of a guidance call, an estimate or a config check. 0 is success, negative values are errors.
//! On any error the command is the documented safe command (all three rates zero: hold the current velocity).
//! Each row: the name, the code, and its one-sentence message (result_message).
#define LANDGUIDE_RESULT_VALUES(V)                                                                             \
  V(Ok, 0, "command computed")                                                                                \
  V(ErrorNonFiniteInput, -1, "a state field is NaN or infinite")                                              \
  V(ErrorInvalidState, -2, "a state field is out of its domain (r_xy < 0, v_p < 0, v_t < 0 or |gamma| > pi/2)") \
  V(ErrorRangeTooSmall, -3, "r_xy is below guards.r_xy_min_m: psi_dot is undefined at the target")            \
  V(ErrorSpeedTooSmall, -4, "v_p is below guards.v_p_min_mps: A is singular (det A = v_p^2 cos gamma)")       \
  V(ErrorFlightPathVertical, -5, "cos(gamma) is below guards.cos_gamma_min: A is singular (det A = v_p^2 cos gamma)") \
  V(ErrorIllConditioned, -6, "the reciprocal condition number of A is below guards.rcond_min")                \
  V(ErrorNonFiniteCommand, -7, "the solve overflowed: the inputs are too large for a finite command")          \
  V(ErrorInvalidConfig, -10, "the config failed validation")                                                  \
  V(ErrorNoMeasurement, -11, "the target estimator has had no fix yet")                                       \
  V(ErrorStaleEstimate, -12, "the newest fix is older than the estimator's max_prediction_s")
#define LANDGUIDE_RESULT_ENUM_(name, value, doc) name = value,
enum class Result : int { LANDGUIDE_RESULT_VALUES(LANDGUIDE_RESULT_ENUM_) };
#undef LANDGUIDE_RESULT_ENUM_

//! Short stable identifier of a result, e.g. "ErrorRangeTooSmall".
const char* result_name(Result result) noexcept;

//! One-sentence description of a result (docs/reference/result-codes.md).
const char* result_message(Result result) noexcept;

//! True for Result::Ok.
constexpr bool is_ok(Result result) noexcept { return result == Result::Ok; }

}  // namespace landguide
