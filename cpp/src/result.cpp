#include "landguide/result.hpp"

namespace landguide {

const char* result_name(Result result) noexcept {
  switch (result) {
    case Result::Ok: return "Ok";
    case Result::ErrorNonFiniteInput: return "ErrorNonFiniteInput";
    case Result::ErrorInvalidState: return "ErrorInvalidState";
    case Result::ErrorRangeTooSmall: return "ErrorRangeTooSmall";
    case Result::ErrorSpeedTooSmall: return "ErrorSpeedTooSmall";
    case Result::ErrorFlightPathVertical: return "ErrorFlightPathVertical";
    case Result::ErrorIllConditioned: return "ErrorIllConditioned";
    case Result::ErrorNonFiniteCommand: return "ErrorNonFiniteCommand";
    case Result::ErrorInvalidConfig: return "ErrorInvalidConfig";
    case Result::ErrorNoMeasurement: return "ErrorNoMeasurement";
    case Result::ErrorStaleEstimate: return "ErrorStaleEstimate";
  }
  return "ErrorUnknown";
}

const char* result_message(Result result) noexcept {
  switch (result) {
    case Result::Ok: return "command computed";
    case Result::ErrorNonFiniteInput: return "a state field is NaN or infinite";
    case Result::ErrorInvalidState:
      return "a state field is out of its domain (r_xy < 0, v_p < 0, v_t < 0 or |gamma| > pi/2)";
    case Result::ErrorRangeTooSmall: return "r_xy is below guards.r_xy_min_m: psi_dot is undefined at the target";
    case Result::ErrorSpeedTooSmall: return "v_p is below guards.v_p_min_mps: A is singular (det A = v_p^2 cos gamma)";
    case Result::ErrorFlightPathVertical:
      return "cos(gamma) is below guards.cos_gamma_min: A is singular (det A = v_p^2 cos gamma)";
    case Result::ErrorIllConditioned: return "the reciprocal condition number of A is below guards.rcond_min";
    case Result::ErrorNonFiniteCommand: return "the solve overflowed: the inputs are too large for a finite command";
    case Result::ErrorInvalidConfig: return "the config failed validation";
    case Result::ErrorNoMeasurement: return "the target estimator has had no fix yet";
    case Result::ErrorStaleEstimate: return "the newest fix is older than the estimator's max_prediction_s";
  }
  return "unknown result code";
}

}  // namespace landguide
