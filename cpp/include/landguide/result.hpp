// landguide — result codes. Errors are values: 0 is success, negative values are errors.
#pragma once

namespace landguide {

//! Result of a guidance call, an estimate or a config check. 0 is success, negative values are errors.
//! On any error the command is the documented safe command (all three rates zero: hold the current velocity).
enum class Result : int {
  Ok = 0,                       //!< command computed
  ErrorNonFiniteInput = -1,     //!< a state field is NaN or infinite
  ErrorInvalidState = -2,       //!< a state field is out of its domain (r_xy < 0, v_p < 0, v_t < 0, |gamma| > pi/2)
  ErrorRangeTooSmall = -3,      //!< r_xy below guards.r_xy_min_m: psi_dot is undefined at the target
  ErrorSpeedTooSmall = -4,      //!< v_p below guards.v_p_min_mps: det(A) = v_p^2 cos(gamma) vanishes
  ErrorFlightPathVertical = -5, //!< cos(gamma) below guards.cos_gamma_min: det(A) vanishes
  ErrorIllConditioned = -6,     //!< reciprocal condition number of A below guards.rcond_min
  ErrorNonFiniteCommand = -7,   //!< the solve overflowed (inputs too large to give a finite command)
  ErrorInvalidConfig = -10,     //!< the config failed validation (see ConfigCheck for the field)
  ErrorNoMeasurement = -11,     //!< the target estimator has had no fix yet
  ErrorStaleEstimate = -12,     //!< asked to predict past the estimator's max_prediction_s from its newest fix
};

//! Short stable identifier of a result, e.g. "ErrorRangeTooSmall".
const char* result_name(Result result) noexcept;

//! One-sentence description of a result (the README's result-code table).
const char* result_message(Result result) noexcept;

//! True for Result::Ok.
constexpr bool is_ok(Result result) noexcept { return result == Result::Ok; }

}  // namespace landguide
