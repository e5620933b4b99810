"""
landguide's compiled guidance core (private: use the `landguide` package).
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AutopilotConfig', 'Command', 'CommandFlag', 'ConfigCheck', 'DeckSetpoint', 'EngagementState', 'FinalApproach', 'FinalApproachConfig', 'FinalHold', 'Finish', 'FinishConfig', 'FixVerdict', 'GainFactors', 'Gains', 'GoAroundConfig', 'Guidance', 'GuidanceConfig', 'HoldEvent', 'Kinematics', 'LandingConfig', 'LandingController', 'LandingEvent', 'LandingOutput', 'LandingReason', 'LandingSim', 'LandingSimConfig', 'LandingSimResult', 'LandingSimStop', 'LandingState', 'LandingTransition', 'LawOutput', 'LawParams', 'Limits', 'LineSetpoint', 'MotionKind', 'MotionSegment', 'MultiStageRule', 'Refusal', 'Result', 'STATE_FIELDS', 'Scheme', 'SetpointKind', 'SimConfig', 'Simulator', 'SingularityGuards', 'StopReason', 'Summary', 'Surface', 'TargetEstimate', 'TargetEstimator', 'TargetEstimatorConfig', 'TargetMotion', 'TargetRates', 'TargetState', 'TouchdownSummary', 'Tuning', 'UavMeasurement', 'VelocitySetpoint', 'XiPredictor', 'XiPredictorConfig', 'acceleration_ned', 'advance_target', 'approach_bearing', 'check_state', 'deck_frame', 'engagement_from_ned', 'evaluate_law', 'evaluate_law_batch', 'go_around_point', 'go_around_range', 'go_around_step', 'integrate_rates', 'k1_sufficient', 'k_equal_time', 'kinematics', 'matrices', 'odd_power', 'polar_from_velocity_ned', 'range_time_lower_bound', 'reaching_gain', 'reaching_time', 'result_message', 'select_gains', 'sliding_variables', 'target_initial', 'target_rates', 'turning_frame_to_ned', 'validate_autopilot_config', 'validate_config', 'validate_final_approach_config', 'validate_finish_config', 'validate_go_around_config', 'validate_landing_config', 'validate_landing_sim_config', 'validate_law_params', 'validate_motion', 'validate_sim_config', 'validate_target_estimator_config', 'validate_xi_predictor_config', 'velocity_ned', 'wrap_angle']
class Result:
    """
    Result codes: 0 is success, negative values are errors.
    
    Members:
    
      Ok
    
      ErrorNonFiniteInput
    
      ErrorInvalidState
    
      ErrorRangeTooSmall
    
      ErrorSpeedTooSmall
    
      ErrorFlightPathVertical
    
      ErrorIllConditioned
    
      ErrorNonFiniteCommand
    
      ErrorInvalidConfig
    
      ErrorNoMeasurement
    
      ErrorStaleEstimate
    """
    ErrorFlightPathVertical: typing.ClassVar[Result]
    ErrorIllConditioned: typing.ClassVar[Result]
    ErrorInvalidConfig: typing.ClassVar[Result]
    ErrorInvalidState: typing.ClassVar[Result]
    ErrorNoMeasurement: typing.ClassVar[Result]
    ErrorNonFiniteCommand: typing.ClassVar[Result]
    ErrorNonFiniteInput: typing.ClassVar[Result]
    ErrorRangeTooSmall: typing.ClassVar[Result]
    ErrorSpeedTooSmall: typing.ClassVar[Result]
    ErrorStaleEstimate: typing.ClassVar[Result]
    Ok: typing.ClassVar[Result]
    __members__: typing.ClassVar[dict[str, Result]]
    @typing.overload
    def __eq__(self, other: Result) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Result) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Surface:
    """
    Which sliding surface is in force.
    
    Members:
    
      OnePhase : Eq. (Sdefn)
    
      Phase1 : Eq. (Sdefn2i): fixed LOS azimuth xi
    
      Phase2 : Eq. (Sdefn2ii)
    """
    OnePhase: typing.ClassVar[Surface]
    Phase1: typing.ClassVar[Surface]
    Phase2: typing.ClassVar[Surface]
    __members__: typing.ClassVar[dict[str, Surface]]
    @typing.overload
    def __eq__(self, other: Surface) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Surface) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Scheme:
    """
    One-phase (Section III) or two-phase (Section V) guidance.
    
    Members:
    
      OnePhase
    
      TwoPhase
    """
    OnePhase: typing.ClassVar[Scheme]
    TwoPhase: typing.ClassVar[Scheme]
    __members__: typing.ClassVar[dict[str, Scheme]]
    @typing.overload
    def __eq__(self, other: Scheme) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Scheme) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Tuning:
    """
    Fixed gains (the paper's tables) or multi-stage re-tuning (Section VI).
    
    Members:
    
      Fixed
    
      MultiStage
    """
    Fixed: typing.ClassVar[Tuning]
    MultiStage: typing.ClassVar[Tuning]
    __members__: typing.ClassVar[dict[str, Tuning]]
    @typing.overload
    def __eq__(self, other: Tuning) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Tuning) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class CommandFlag:
    """
    Bits of Command.flags.
    
    Members:
    
      GuardSpeed : Algorithm 1: v_p < M1 and v_p_dot < 0, v_p_dot set to 0
    
      GuardFlightPath : Algorithm 1: cos(gamma) < M2 and gamma_dot gamma > 0
    
      ClampVpDot : |v_p_dot| clamped to N1
    
      ClampAlphaPDot : |alpha_p_dot| clamped to N2
    
      ClampGammaDot : |gamma_dot| clamped to N3
    
      PhaseSwitched : phase 1 -> 2 on this step
    
      StageSwitched : a new stage began on this step
    
      TurnAround : M1 guard while heading away from the LOS: turning toward it at N2
    """
    ClampAlphaPDot: typing.ClassVar[CommandFlag]
    ClampGammaDot: typing.ClassVar[CommandFlag]
    ClampVpDot: typing.ClassVar[CommandFlag]
    GuardFlightPath: typing.ClassVar[CommandFlag]
    GuardSpeed: typing.ClassVar[CommandFlag]
    PhaseSwitched: typing.ClassVar[CommandFlag]
    StageSwitched: typing.ClassVar[CommandFlag]
    TurnAround: typing.ClassVar[CommandFlag]
    __members__: typing.ClassVar[dict[str, CommandFlag]]
    @typing.overload
    def __and__(self, other: CommandFlag) -> int:
        ...
    @typing.overload
    def __and__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    @typing.overload
    def __eq__(self, other: CommandFlag) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    @typing.overload
    def __ge__(self, other: CommandFlag) -> bool:
        ...
    @typing.overload
    def __ge__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    @typing.overload
    def __gt__(self, other: CommandFlag) -> bool:
        ...
    @typing.overload
    def __gt__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __invert__(self) -> typing.Any:
        ...
    @typing.overload
    def __le__(self, other: CommandFlag) -> bool:
        ...
    @typing.overload
    def __le__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def __lt__(self, other: CommandFlag) -> bool:
        ...
    @typing.overload
    def __lt__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: CommandFlag) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    @typing.overload
    def __or__(self, other: CommandFlag) -> int:
        ...
    @typing.overload
    def __or__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    @typing.overload
    def __rand__(self, other: CommandFlag) -> int:
        ...
    @typing.overload
    def __rand__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @typing.overload
    def __ror__(self, other: CommandFlag) -> int:
        ...
    @typing.overload
    def __ror__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    @typing.overload
    def __rxor__(self, other: CommandFlag) -> int:
        ...
    @typing.overload
    def __rxor__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @typing.overload
    def __xor__(self, other: CommandFlag) -> int:
        ...
    @typing.overload
    def __xor__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class EngagementState:
    """
    Engagement state (paper Section II-B). Units m, m/s, rad, rad/s, rad/s^2; bearings from North toward East; r_z is target height minus UAV height.
    """
    @staticmethod
    def from_array(values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> EngagementState:
        """
        A state from 11 values in STATE_FIELDS order.
        """
    def __init__(self, *, r_xy: typing.SupportsFloat | typing.SupportsIndex = 0.0, r_z: typing.SupportsFloat | typing.SupportsIndex = 0.0, psi: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, gamma: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_t: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_ddot: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_array(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The 11 fields in STATE_FIELDS order.
        """
    @property
    def alpha_p(self) -> float:
        """
        UAV heading, bearing from North, rad
        """
    @alpha_p.setter
    def alpha_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_t(self) -> float:
        """
        target heading, bearing from North, rad
        """
    @alpha_t.setter
    def alpha_t(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_t_ddot(self) -> float:
        """
        target heading acceleration, rad/s^2
        """
    @alpha_t_ddot.setter
    def alpha_t_ddot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_t_dot(self) -> float:
        """
        target heading rate, rad/s
        """
    @alpha_t_dot.setter
    def alpha_t_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        UAV flight-path angle, rad, positive climbing
        """
    @gamma.setter
    def gamma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psi(self) -> float:
        """
        LOS azimuth UAV -> target, bearing from North, rad
        """
    @psi.setter
    def psi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_xy(self) -> float:
        """
        horizontal range UAV -> target, m (>= 0)
        """
    @r_xy.setter
    def r_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_z(self) -> float:
        """
        target height minus UAV height, m (negative: UAV above)
        """
    @r_z.setter
    def r_z(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p(self) -> float:
        """
        UAV speed, m/s
        """
    @v_p.setter
    def v_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_t(self) -> float:
        """
        target speed, m/s
        """
    @v_t.setter
    def v_t(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_t_dot(self) -> float:
        """
        target speed rate, m/s^2
        """
    @v_t_dot.setter
    def v_t_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Kinematics:
    """
    Kinematics derived from a state (Eqs. Rxydot, Rzdot, psidot).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def psi_dot(self) -> float:
        """
        rad/s, Eq. (psidot)
        """
    @property
    def r(self) -> float:
        """
        range, m
        """
    @property
    def r_xy_dot(self) -> float:
        """
        m/s, Eq. (Rxydot)
        """
    @property
    def r_z_dot(self) -> float:
        """
        m/s, Eq. (Rzdot)
        """
    @property
    def theta(self) -> float:
        """
        LOS elevation atan2(-r_z, r_xy), rad
        """
class Gains:
    """
    The six gains: k_a, k_b, k_c (surface, Eq. Sdefn) and k_1..k_3 (Eq. Sdotdefn).
    """
    def __init__(self, *, k_a: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_b: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_c: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_1: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_2: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_3: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def k_1(self) -> float:
        """
        reaching gain of S1
        """
    @k_1.setter
    def k_1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_2(self) -> float:
        """
        reaching gain of S2
        """
    @k_2.setter
    def k_2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_3(self) -> float:
        """
        reaching gain of S3
        """
    @k_3.setter
    def k_3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_a(self) -> float:
        """
        decay rate of r_xy on the surface, 1/s
        """
    @k_a.setter
    def k_a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_b(self) -> float:
        """
        decay rate of r_z + tan(theta_des) r_xy, 1/s
        """
    @k_b.setter
    def k_b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_c(self) -> float:
        """
        decay rate of the azimuth error, 1/s
        """
    @k_c.setter
    def k_c(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Limits:
    """
    Algorithm 1: guards M1, M2 and symmetric clamps N1..N3 (paper Section IV).
    """
    def __init__(self, *, v_p_dot_max: typing.SupportsFloat | typing.SupportsIndex = 10.0, alpha_p_dot_max: typing.SupportsFloat | typing.SupportsIndex = 1.5707963267948966, gamma_dot_max: typing.SupportsFloat | typing.SupportsIndex = 1.5707963267948966, v_p_min: typing.SupportsFloat | typing.SupportsIndex = 0.1, cos_gamma_min: typing.SupportsFloat | typing.SupportsIndex = 0.15, turn_around: bool = True) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def alpha_p_dot_max(self) -> float:
        """
        N2, rad/s
        """
    @alpha_p_dot_max.setter
    def alpha_p_dot_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cos_gamma_min(self) -> float:
        """
        M2
        """
    @cos_gamma_min.setter
    def cos_gamma_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma_dot_max(self) -> float:
        """
        N3, rad/s
        """
    @gamma_dot_max.setter
    def gamma_dot_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_around(self) -> bool:
        """
        M1 guard while heading away from the LOS: turn toward it at N2 (ours, not the paper's)
        """
    @turn_around.setter
    def turn_around(self, arg0: bool) -> None:
        ...
    @property
    def v_p_dot_max(self) -> float:
        """
        N1, m/s^2
        """
    @v_p_dot_max.setter
    def v_p_dot_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p_min(self) -> float:
        """
        M1, m/s
        """
    @v_p_min.setter
    def v_p_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SingularityGuards:
    """
    Where the solve is refused rather than attempted.
    """
    def __init__(self, *, r_xy_min_m: typing.SupportsFloat | typing.SupportsIndex = 0.001, v_p_min_mps: typing.SupportsFloat | typing.SupportsIndex = 0.001, cos_gamma_min: typing.SupportsFloat | typing.SupportsIndex = 1e-06, rcond_min: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def cos_gamma_min(self) -> float:
        """
        refuse below this cos(gamma)
        """
    @cos_gamma_min.setter
    def cos_gamma_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_xy_min_m(self) -> float:
        """
        refuse below this r_xy, m
        """
    @r_xy_min_m.setter
    def r_xy_min_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rcond_min(self) -> float:
        """
        refuse below this reciprocal condition of A
        """
    @rcond_min.setter
    def rcond_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p_min_mps(self) -> float:
        """
        refuse below this v_p, m/s
        """
    @v_p_min_mps.setter
    def v_p_min_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LawParams:
    """
    Everything the law needs besides the state (for the pure functions).
    """
    def __init__(self, *, surface: Surface = Surface.OnePhase, gains: Gains = ..., theta_des: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, xi: typing.SupportsFloat | typing.SupportsIndex = 0.0, n: typing.SupportsInt | typing.SupportsIndex = 3, m: typing.SupportsInt | typing.SupportsIndex = 5, limits: Limits = ..., guards: SingularityGuards = ...) -> None:
        ...
    @property
    def gains(self) -> Gains:
        """
        gains in force
        """
    @gains.setter
    def gains(self, arg0: Gains) -> None:
        ...
    @property
    def guards(self) -> SingularityGuards:
        """
        refusal thresholds
        """
    @guards.setter
    def guards(self, arg0: SingularityGuards) -> None:
        ...
    @property
    def limits(self) -> Limits:
        """
        Algorithm 1
        """
    @limits.setter
    def limits(self, arg0: Limits) -> None:
        ...
    @property
    def m(self) -> int:
        """
        exponent denominator
        """
    @m.setter
    def m(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def n(self) -> int:
        """
        exponent numerator
        """
    @n.setter
    def n(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def surface(self) -> Surface:
        """
        sliding-variable form
        """
    @surface.setter
    def surface(self, arg0: Surface) -> None:
        ...
    @property
    def theta_des(self) -> float:
        """
        desired LOS elevation, rad
        """
    @theta_des.setter
    def theta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def xi(self) -> float:
        """
        phase-1 LOS azimuth, rad
        """
    @xi.setter
    def xi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t, rad
        """
    @zeta_des.setter
    def zeta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LawOutput:
    """
    One evaluation of the law.
    """
    @property
    def flags(self) -> int:
        """
        CommandFlag bits
        """
    @property
    def kinematics(self) -> Kinematics:
        """
        kinematics at the state
        """
    @property
    def sliding(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (S1, S2, S3)
        """
    @property
    def status(self) -> Result:
        """
        Result
        """
    @property
    def u(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (v_p_dot, alpha_p_dot, gamma_dot) after Algorithm 1
        """
    @property
    def u_raw(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        A^-1 B
        """
class GainFactors:
    """
    Factors of the automatic gain selection (Section III-D).
    """
    def __init__(self, *, c: typing.SupportsFloat | typing.SupportsIndex = 1.5, kb_over_ka: typing.SupportsFloat | typing.SupportsIndex = 3.0, kc_over_ka: typing.SupportsFloat | typing.SupportsIndex = 2.0, k1_margin: typing.SupportsFloat | typing.SupportsIndex = 1.0, k_min: typing.SupportsFloat | typing.SupportsIndex = 0.01) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def c(self) -> float:
        """
        k_a = c / max(r_xy0, floor)
        """
    @c.setter
    def c(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k1_margin(self) -> float:
        """
        k_1 = margin x the sufficient value
        """
    @k1_margin.setter
    def k1_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_min(self) -> float:
        """
        floor of k_1, k_2, k_3
        """
    @k_min.setter
    def k_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kb_over_ka(self) -> float:
        """
        k_b / k_a
        """
    @kb_over_ka.setter
    def kb_over_ka(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kc_over_ka(self) -> float:
        """
        k_c / k_a
        """
    @kc_over_ka.setter
    def kc_over_ka(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MultiStageRule:
    """
    Section VI's multi-stage re-tuning plus our finish.
    """
    def __init__(self, *, factors: GainFactors = ..., stage_shrink_ratio: typing.SupportsFloat | typing.SupportsIndex = 0.5, stage_regrow_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, r_xy_floor_m: typing.SupportsFloat | typing.SupportsIndex = 3.0, final_kb_over_ka: typing.SupportsFloat | typing.SupportsIndex = 6.0, final_kc_over_ka: typing.SupportsFloat | typing.SupportsIndex = 8.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def factors(self) -> GainFactors:
        """
        selection factors of the ordinary stages
        """
    @factors.setter
    def factors(self, arg0: GainFactors) -> None:
        ...
    @property
    def final_kb_over_ka(self) -> float:
        """
        k_b / k_a of the final stage
        """
    @final_kb_over_ka.setter
    def final_kb_over_ka(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_kc_over_ka(self) -> float:
        """
        k_c / k_a of the final stage
        """
    @final_kc_over_ka.setter
    def final_kc_over_ka(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_xy_floor_m(self) -> float:
        """
        no ordinary re-tuning below this, m
        """
    @r_xy_floor_m.setter
    def r_xy_floor_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stage_regrow_m(self) -> float:
        """
        new stage at r_xy >= r0 + this, m
        """
    @stage_regrow_m.setter
    def stage_regrow_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stage_shrink_ratio(self) -> float:
        """
        new stage at r_xy <= ratio x r0
        """
    @stage_shrink_ratio.setter
    def stage_shrink_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GuidanceConfig:
    """
    Everything a Guidance is built from (paper defaults).
    """
    def __init__(self, *, scheme: Scheme = Scheme.TwoPhase, tuning: Tuning = Tuning.MultiStage, theta_des: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, xi: typing.SupportsFloat | typing.SupportsIndex = 0.0, r_switch_m: typing.SupportsFloat | typing.SupportsIndex = 7.5, n: typing.SupportsInt | typing.SupportsIndex = 3, m: typing.SupportsInt | typing.SupportsIndex = 5, gains: Gains = ..., gains_phase2: Gains = ..., multistage: MultiStageRule = ..., limits: Limits = ..., guards: SingularityGuards = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def gains(self) -> Gains:
        """
        Fixed: one-phase or phase-1 gains
        """
    @gains.setter
    def gains(self, arg0: Gains) -> None:
        ...
    @property
    def gains_phase2(self) -> Gains:
        """
        Fixed, two-phase: phase-2 gains
        """
    @gains_phase2.setter
    def gains_phase2(self, arg0: Gains) -> None:
        ...
    @property
    def guards(self) -> SingularityGuards:
        """
        refusal thresholds
        """
    @guards.setter
    def guards(self, arg0: SingularityGuards) -> None:
        ...
    @property
    def limits(self) -> Limits:
        """
        Algorithm 1
        """
    @limits.setter
    def limits(self, arg0: Limits) -> None:
        ...
    @property
    def m(self) -> int:
        """
        exponent denominator
        """
    @m.setter
    def m(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def multistage(self) -> MultiStageRule:
        """
        MultiStage: the rule
        """
    @multistage.setter
    def multistage(self, arg0: MultiStageRule) -> None:
        ...
    @property
    def n(self) -> int:
        """
        exponent numerator
        """
    @n.setter
    def n(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def r_switch_m(self) -> float:
        """
        phase switch range, m
        """
    @r_switch_m.setter
    def r_switch_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def scheme(self) -> Scheme:
        """
        one- or two-phase
        """
    @scheme.setter
    def scheme(self, arg0: Scheme) -> None:
        ...
    @property
    def theta_des(self) -> float:
        """
        desired LOS elevation at touchdown, rad
        """
    @theta_des.setter
    def theta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tuning(self) -> Tuning:
        """
        fixed or multi-stage gains
        """
    @tuning.setter
    def tuning(self, arg0: Tuning) -> None:
        ...
    @property
    def xi(self) -> float:
        """
        phase-1 LOS azimuth, rad
        """
    @xi.setter
    def xi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t at touchdown, rad
        """
    @zeta_des.setter
    def zeta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ConfigCheck:
    """
    What validation found.
    """
    def __repr__(self) -> str:
        ...
    @property
    def code(self) -> Result:
        """
        Result.Ok or Result.ErrorInvalidConfig
        """
    @property
    def field(self) -> str:
        """
        offending field
        """
    @property
    def message(self) -> str:
        """
        why
        """
class Command:
    """
    The command of one guidance step.
    """
    def __init__(self) -> None:
        """
        A zero command with stage 0 (no step has written it): a buffer for Guidance.step's out.
        """
    def __repr__(self) -> str:
        ...
    @property
    def alpha_p_dot(self) -> float:
        """
        commanded heading rate, rad/s
        """
    @property
    def flags(self) -> int:
        """
        CommandFlag bits
        """
    @property
    def gains(self) -> Gains:
        """
        gains in force
        """
    @property
    def gamma_dot(self) -> float:
        """
        commanded flight-path-angle rate, rad/s
        """
    @property
    def kinematics(self) -> Kinematics:
        """
        kinematics at the state
        """
    @property
    def ok(self) -> bool:
        """
        status is Ok
        """
    @property
    def phase(self) -> int:
        """
        0 one-phase, 1 or 2 two-phase
        """
    @property
    def sliding(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (S1, S2, S3)
        """
    @property
    def stage(self) -> int:
        """
        stage number from 1
        """
    @property
    def status(self) -> Result:
        """
        Result
        """
    @property
    def u(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (v_p_dot, alpha_p_dot, gamma_dot)
        """
    @property
    def u_raw(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        A^-1 B before Algorithm 1
        """
    @property
    def v_p_dot(self) -> float:
        """
        commanded speed rate, m/s^2
        """
class VelocitySetpoint:
    """
    The velocity setpoint the rates integrate into.
    """
    def __init__(self, *, v_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, gamma: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def alpha_p(self) -> float:
        """
        heading, bearing from North, rad
        """
    @alpha_p.setter
    def alpha_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        flight-path angle, rad, positive climbing
        """
    @gamma.setter
    def gamma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p(self) -> float:
        """
        speed, m/s
        """
    @v_p.setter
    def v_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Guidance:
    """
    The stateful guidance law: build once from a config, step once per period.
    """
    def __init__(self, config: GuidanceConfig = ...) -> None:
        """
        Raises ConfigError (with .code and .field) on an invalid config.
        """
    def __repr__(self) -> str:
        ...
    @typing.overload
    def _call_floor(self, state: EngagementState) -> Command:
        """
        step(state)'s call with its argument and result and no step: the binding's own cost (benchmarks/bench_python.py).
        """
    @typing.overload
    def _call_floor(self, state: EngagementState, out: Command) -> Command:
        """
        step(state, out)'s call with its arguments and result and no step.
        """
    def reset(self) -> None:
        """
        Start a new engagement.
        """
    def set_xi(self, xi_rad: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Sets the phase-1 LOS azimuth xi, rad, for the steps that follow (e.g. alpha_t + zeta_des). Raises ValueError on a non-finite value.
        """
    @typing.overload
    def step(self, state: EngagementState) -> Command:
        """
        One step; errors are values: see Command.status (the command is then zero).
        """
    @typing.overload
    def step(self, state: EngagementState, out: Command) -> Command:
        """
        The same step written into out (a Command), which is returned: no new object per step, for a loop at a high rate.
        """
    @property
    def config(self) -> GuidanceConfig:
        """
        the config
        """
    @property
    def gains(self) -> Gains:
        """
        gains in force
        """
    @property
    def phase(self) -> int:
        """
        current phase
        """
    @property
    def stage(self) -> int:
        """
        current stage (0 before the first step)
        """
    @property
    def stage_start_r_xy_m(self) -> float:
        """
        r_xy when the stage began, m
        """
class MotionKind:
    """
    The ground vehicle's motion model.
    
    Members:
    
      Stationary
    
      Straight
    
      ConstantTurn
    
      SinusoidalTurn
    
      ConstantAcceleration
    
      Schedule
    """
    ConstantAcceleration: typing.ClassVar[MotionKind]
    ConstantTurn: typing.ClassVar[MotionKind]
    Schedule: typing.ClassVar[MotionKind]
    SinusoidalTurn: typing.ClassVar[MotionKind]
    Stationary: typing.ClassVar[MotionKind]
    Straight: typing.ClassVar[MotionKind]
    __members__: typing.ClassVar[dict[str, MotionKind]]
    @typing.overload
    def __eq__(self, other: MotionKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: MotionKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class MotionSegment:
    """
    One piece of a schedule: duration, speed rate, heading rate.
    """
    def __init__(self, *, duration_s: typing.SupportsFloat | typing.SupportsIndex, accel_mps2: typing.SupportsFloat | typing.SupportsIndex = 0.0, turn_rate_rads: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def accel_mps2(self) -> float:
        """
        m/s^2
        """
    @accel_mps2.setter
    def accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def duration_s(self) -> float:
        """
        s
        """
    @duration_s.setter
    def duration_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_rate_rads(self) -> float:
        """
        rad/s
        """
    @turn_rate_rads.setter
    def turn_rate_rads(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TargetMotion:
    """
    A motion model of the ground vehicle, as plain data.
    """
    def __init__(self, *, kind: MotionKind = MotionKind.Stationary, speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, heading_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, turn_rate_rads: typing.SupportsFloat | typing.SupportsIndex = 0.0, amplitude_rads: typing.SupportsFloat | typing.SupportsIndex = 0.0, omega_rads: typing.SupportsFloat | typing.SupportsIndex = 0.0, accel_mps2: typing.SupportsFloat | typing.SupportsIndex = 0.0, speed_max_mps: typing.SupportsFloat | typing.SupportsIndex = 1000000000.0, segments: collections.abc.Sequence[MotionSegment] = []) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def accel_mps2(self) -> float:
        """
        ConstantAcceleration: m/s^2
        """
    @accel_mps2.setter
    def accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def amplitude_rads(self) -> float:
        """
        SinusoidalTurn: A, rad/s
        """
    @amplitude_rads.setter
    def amplitude_rads(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_rad(self) -> float:
        """
        initial heading, rad
        """
    @heading_rad.setter
    def heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kind(self) -> MotionKind:
        """
        the model
        """
    @kind.setter
    def kind(self, arg0: MotionKind) -> None:
        ...
    @property
    def omega_rads(self) -> float:
        """
        SinusoidalTurn: w, rad/s
        """
    @omega_rads.setter
    def omega_rads(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def segments(self) -> list[MotionSegment]:
        """
        Schedule: the segments
        """
    @property
    def speed_max_mps(self) -> float:
        """
        speed ceiling, m/s
        """
    @speed_max_mps.setter
    def speed_max_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        initial speed, m/s
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_rate_rads(self) -> float:
        """
        ConstantTurn: rad/s
        """
    @turn_rate_rads.setter
    def turn_rate_rads(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TargetRates:
    """
    The vehicle's rates the law reads.
    """
    def __init__(self, *, v_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_ddot: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    @property
    def alpha_t_ddot(self) -> float:
        """
        rad/s^2
        """
    @alpha_t_ddot.setter
    def alpha_t_ddot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_t_dot(self) -> float:
        """
        rad/s
        """
    @alpha_t_dot.setter
    def alpha_t_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_t_dot(self) -> float:
        """
        m/s^2
        """
    @v_t_dot.setter
    def v_t_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TargetState:
    """
    The vehicle's horizontal state.
    """
    def __init__(self, *, north_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, east_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, heading_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def east_m(self) -> float:
        """
        m
        """
    @east_m.setter
    def east_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_rad(self) -> float:
        """
        rad (continuous, not wrapped)
        """
    @heading_rad.setter
    def heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def north_m(self) -> float:
        """
        m
        """
    @north_m.setter
    def north_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        m/s
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TargetEstimatorConfig:
    """
    The target estimator's tuning and measurement model.
    """
    def __init__(self, *, latency_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, accel_noise: typing.SupportsFloat | typing.SupportsIndex = 0.5, turn_snap_noise: typing.SupportsFloat | typing.SupportsIndex = 1.0, pos_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.1, vel_sigma_mps: typing.SupportsFloat | typing.SupportsIndex = 0.1, heading_sigma_rad: typing.SupportsFloat | typing.SupportsIndex = 0.02, gate_pos_m: typing.SupportsFloat | typing.SupportsIndex = 3.0, gate_vel_mps: typing.SupportsFloat | typing.SupportsIndex = 3.0, gate_heading_rad: typing.SupportsFloat | typing.SupportsIndex = 0.8, reset_after_s: typing.SupportsFloat | typing.SupportsIndex = 2.0, max_prediction_s: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def accel_noise(self) -> float:
        """
        w_a's spectral density, m/s^3/sqrt(Hz)
        """
    @accel_noise.setter
    def accel_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_heading_rad(self) -> float:
        """
        heading residual never gated, rad
        """
    @gate_heading_rad.setter
    def gate_heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_pos_m(self) -> float:
        """
        position residual never gated, m
        """
    @gate_pos_m.setter
    def gate_pos_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_vel_mps(self) -> float:
        """
        velocity residual never gated, m/s
        """
    @gate_vel_mps.setter
    def gate_vel_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_sigma_rad(self) -> float:
        """
        heading fix 1-sigma, rad
        """
    @heading_sigma_rad.setter
    def heading_sigma_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_s(self) -> float:
        """
        a fix's age at reception when it gives none, s
        """
    @latency_s.setter
    def latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_prediction_s(self) -> float:
        """
        the longest the model predicts across, s
        """
    @max_prediction_s.setter
    def max_prediction_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pos_sigma_m(self) -> float:
        """
        position fix 1-sigma, m
        """
    @pos_sigma_m.setter
    def pos_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reset_after_s(self) -> float:
        """
        gated this long: restart, s
        """
    @reset_after_s.setter
    def reset_after_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_snap_noise(self) -> float:
        """
        w_w's spectral density, rad/s^4/sqrt(Hz)
        """
    @turn_snap_noise.setter
    def turn_snap_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def vel_sigma_mps(self) -> float:
        """
        velocity fix 1-sigma, m/s
        """
    @vel_sigma_mps.setter
    def vel_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FixVerdict:
    """
    What the target estimator did with a fix (negative: not used).
    
    Members:
    
      Used
    
      Started
    
      Restarted
    
      Gated
    
      NonFinite
    
      OutOfOrder
    
      InvalidConfig
    """
    Gated: typing.ClassVar[FixVerdict]
    InvalidConfig: typing.ClassVar[FixVerdict]
    NonFinite: typing.ClassVar[FixVerdict]
    OutOfOrder: typing.ClassVar[FixVerdict]
    Restarted: typing.ClassVar[FixVerdict]
    Started: typing.ClassVar[FixVerdict]
    Used: typing.ClassVar[FixVerdict]
    __members__: typing.ClassVar[dict[str, FixVerdict]]
    @typing.overload
    def __eq__(self, other: FixVerdict) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: FixVerdict) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def used(self) -> bool:
        """
        the fix was used
        """
    @property
    def value(self) -> int:
        ...
class TargetEstimate:
    """
    The vehicle's state at one time, in the law's variables.
    """
    def __init__(self, *, t_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, north_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, east_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_t: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_ddot: typing.SupportsFloat | typing.SupportsIndex = 0.0, age_s: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def age_s(self) -> float:
        """
        time since the newest fix used was taken, s
        """
    @property
    def alpha_t(self) -> float:
        """
        heading of the motion, rad
        """
    @property
    def alpha_t_ddot(self) -> float:
        """
        heading acceleration, rad/s^2
        """
    @property
    def alpha_t_dot(self) -> float:
        """
        heading rate, rad/s
        """
    @property
    def east_m(self) -> float:
        """
        position East, m
        """
    @property
    def north_m(self) -> float:
        """
        position North, m
        """
    @property
    def t_s(self) -> float:
        """
        the time it is predicted to, s
        """
    @property
    def v_t(self) -> float:
        """
        speed along the direction of motion, m/s
        """
    @property
    def v_t_dot(self) -> float:
        """
        speed rate, m/s^2
        """
class TargetEstimator:
    """
    The ground vehicle's EKF (constant acceleration, constant turn jerk): fixes in, the law's target variables out, predicted to the guidance's time.
    """
    def __init__(self, config: TargetEstimatorConfig = ...) -> None:
        """
        Raises ConfigError (with .code and .field) on a bad config.
        """
    def at(self, t_s: typing.SupportsFloat | typing.SupportsIndex) -> TargetEstimate:
        """
        The state predicted to t_s. Raises RuntimeError before the first fix or past max_prediction_s, ValueError for a non-finite t_s.
        """
    def reset(self) -> None:
        """
        Forget every fix (the counters too).
        """
    def update(self, received_s: typing.SupportsFloat | typing.SupportsIndex, north_m: typing.SupportsFloat | typing.SupportsIndex, east_m: typing.SupportsFloat | typing.SupportsIndex, vel_ne_mps: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(2)"] | None = None, heading_rad: typing.SupportsFloat | typing.SupportsIndex | None = None, age_s: typing.SupportsFloat | typing.SupportsIndex | None = None) -> FixVerdict:
        """
        One fix, received at received_s and taken age_s earlier (default: config.latency_s). The verdict's .used says whether it was used; a bad fix is refused, never raised.
        """
    @property
    def config(self) -> TargetEstimatorConfig:
        """
        the config
        """
    @property
    def covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[8, 8]"]:
        """
        its covariance, a copy
        """
    @property
    def gap_restarts(self) -> int:
        """
        restarts after a gap past max_prediction_s
        """
    @property
    def gated(self) -> int:
        """
        fixes refused by the innovation gate
        """
    @property
    def initialized(self) -> bool:
        """
        a fix has been used
        """
    @property
    def last_measurement_s(self) -> float:
        """
        when the newest fix used was taken, s (-inf before one)
        """
    @property
    def latency_s(self) -> float:
        """
        config.latency_s
        """
    @property
    def rejected(self) -> int:
        """
        fixes not used, for any reason
        """
    @property
    def reset_after_s(self) -> float:
        """
        config.reset_after_s
        """
    @property
    def resets(self) -> int:
        """
        restarts after reset_after_s of gated fixes
        """
    @property
    def state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[8, 1]"]:
        """
        the state (n, e, v, alpha, omega, a, omega_dot, omega_ddot) at t_s, a copy
        """
    @property
    def t_s(self) -> float:
        """
        the time the state is at, s (-inf before a fix)
        """
class FinalApproachConfig:
    """
    The final approach's shape, speeds and loops.
    """
    def __init__(self, *, theta_des: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, touchdown_r_xy_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, touchdown_r_z_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.2, shape: typing.SupportsFloat | typing.SupportsIndex = 3.0, track_ki: typing.SupportsFloat | typing.SupportsIndex = 0.6, track_int_max_m: typing.SupportsFloat | typing.SupportsIndex = 0.75, track_kd: typing.SupportsFloat | typing.SupportsIndex = 0.5, lead_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, lead_fade_rads2: typing.SupportsFloat | typing.SupportsIndex = 0.17453292519943295, hold_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, hold_min_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, hold_err_m: typing.SupportsFloat | typing.SupportsIndex = 0.025, hold_ease_s: typing.SupportsFloat | typing.SupportsIndex = 0.5, hold_max_s: typing.SupportsFloat | typing.SupportsIndex = 8.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def hold_ease_s(self) -> float:
        """
        closing eased over this, s
        """
    @hold_ease_s.setter
    def hold_ease_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_err_m(self) -> float:
        """
        hold when farther across the line, m
        """
    @hold_err_m.setter
    def hold_err_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_m(self) -> float:
        """
        hold window's far end before the box, m (0: off)
        """
    @hold_m.setter
    def hold_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_max_s(self) -> float:
        """
        holding in all at most, s
        """
    @hold_max_s.setter
    def hold_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_min_m(self) -> float:
        """
        hold window's near end, m
        """
    @hold_min_m.setter
    def hold_min_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lead_fade_rads2(self) -> float:
        """
        lead fade, rad/s^2
        """
    @lead_fade_rads2.setter
    def lead_fade_rads2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lead_s(self) -> float:
        """
        feed-forward lead, s
        """
    @lead_s.setter
    def lead_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def shape(self) -> float:
        """
        the offset shrinks as (distance past the box)^shape
        """
    @shape.setter
    def shape(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        closing speed at the box, m/s
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_des(self) -> float:
        """
        desired LOS elevation, rad
        """
    @theta_des.setter
    def theta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_xy_m(self) -> float:
        """
        the box's r_xy, m
        """
    @touchdown_r_xy_m.setter
    def touchdown_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_z_m(self) -> float:
        """
        the box's |r_z|, m
        """
    @touchdown_r_z_m.setter
    def touchdown_r_z_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_int_max_m(self) -> float:
        """
        integral bound, m
        """
    @track_int_max_m.setter
    def track_int_max_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_kd(self) -> float:
        """
        damping, 1/s
        """
    @track_kd.setter
    def track_kd(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_ki(self) -> float:
        """
        integral loop gain, 1/s
        """
    @track_ki.setter
    def track_ki(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t, rad
        """
    @zeta_des.setter
    def zeta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HoldEvent:
    """
    What the final approach's hold gate did in a cycle.
    
    Members:
    
      Unchanged
    
      Holding
    
      OnLineAgain
    
      HeldTooLong
    
      InsideHoldMin
    """
    HeldTooLong: typing.ClassVar[HoldEvent]
    Holding: typing.ClassVar[HoldEvent]
    InsideHoldMin: typing.ClassVar[HoldEvent]
    OnLineAgain: typing.ClassVar[HoldEvent]
    Unchanged: typing.ClassVar[HoldEvent]
    __members__: typing.ClassVar[dict[str, HoldEvent]]
    @typing.overload
    def __eq__(self, other: HoldEvent) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: HoldEvent) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class FinalHold:
    """
    The final approach's hold gate: its closing factor, eased.
    """
    def __init__(self) -> None:
        ...
    def update(self, config: FinalApproachConfig, has_err: bool, across_m: typing.SupportsFloat | typing.SupportsIndex, to_box_m: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> HoldEvent:
        """
        One cycle; the event it gave.
        """
    @property
    def closing(self) -> float:
        """
        1 closing, 0 held
        """
    @property
    def held_s(self) -> float:
        """
        held in all, s
        """
    @property
    def holding(self) -> bool:
        """
        holding now
        """
class LineSetpoint:
    """
    One cycle's setpoint of the final approach (NED) and its loop.
    """
    def __init__(self) -> None:
        ...
    @property
    def acc_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s^2
        """
    @property
    def across_m(self) -> float:
        """
        the error across the line the gate judged, m
        """
    @property
    def err_deck(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the line's point less the UAV, deck frame, m
        """
    @property
    def hold(self) -> HoldEvent:
        """
        what the hold gate did
        """
    @property
    def integral_deck(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the integral loop's state, deck frame, m
        """
    @property
    def pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @property
    def to_box_m(self) -> float:
        """
        the point's distance to the box, m
        """
    @property
    def vel_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s
        """
class FinalApproach:
    """
    The final approach: a line in the deck's frame to the box.
    """
    def __init__(self, config: FinalApproachConfig = ...) -> None:
        """
        Raises ConfigError (with .code and .field) on a bad config.
        """
    def line_point(self, deck: TargetEstimate, s: typing.SupportsFloat | typing.SupportsIndex, closing: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        """
        (position, velocity, acceleration) NED of the line's point at distance s, for the deck's state.
        """
    def start(self, deck: TargetEstimate, uav_pos_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], uav_vel_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], min_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        The line from the UAV's measured position and velocity (NED, m, m/s) and the deck's estimate, closing at
        no less than min_speed_mps where it begins.
        """
    def step(self, deck: TargetEstimate, uav_pos_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], uav_vel_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dt_s: typing.SupportsFloat | typing.SupportsIndex) -> LineSetpoint:
        """
        One cycle: the setpoint to fly and the loop's state.
        """
    @property
    def config(self) -> FinalApproachConfig:
        """
        the config
        """
    @property
    def e0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the UAV's offset from the line at the start, m
        """
    @property
    def hold(self) -> FinalHold:
        """
        the hold gate
        """
    @property
    def integral_deck(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the integral loop's state, m
        """
    @property
    def s(self) -> float:
        """
        the point's distance along the line, m
        """
    @property
    def s0(self) -> float:
        """
        where the speed profile begins, m
        """
    @property
    def s_box(self) -> float:
        """
        the box's distance along the line, m
        """
    @property
    def started(self) -> bool:
        """
        start() has been called
        """
    @property
    def u(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the line's direction, deck frame
        """
    @property
    def v0(self) -> float:
        """
        the closing speed it began at, m/s
        """
class XiPredictorConfig:
    """
    Phase 1's xi predictor: the touchdown's bearing at phase 2.
    """
    def __init__(self, *, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, r_switch_m: typing.SupportsFloat | typing.SupportsIndex = 7.5, window_s: typing.SupportsFloat | typing.SupportsIndex = 8.0, min_closing_mps: typing.SupportsFloat | typing.SupportsIndex = 1.0, tau_s: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def min_closing_mps(self) -> float:
        """
        least closing speed for t_go, m/s
        """
    @min_closing_mps.setter
    def min_closing_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_switch_m(self) -> float:
        """
        the guidance's phase switch range, m
        """
    @r_switch_m.setter
    def r_switch_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau_s(self) -> float:
        """
        xi's smoothing time constant, s
        """
    @tau_s.setter
    def tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def window_s(self) -> float:
        """
        the headings the line is fitted to, s
        """
    @window_s.setter
    def window_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t, rad
        """
    @zeta_des.setter
    def zeta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class XiPredictor:
    """
    Phase 1's xi, cycle by cycle (use with Guidance.set_xi).
    """
    def __init__(self, config: XiPredictorConfig = ...) -> None:
        """
        Raises ConfigError (with .code and .field) on a bad config.
        """
    def reset(self) -> None:
        """
        Forget the headings and xi.
        """
    def update(self, t_s: typing.SupportsFloat | typing.SupportsIndex, alpha_t_rad: typing.SupportsFloat | typing.SupportsIndex, r_xy_m: typing.SupportsFloat | typing.SupportsIndex, r_xy_dot_mps: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        One cycle: the deck's heading, the engagement's r_xy and r_xy_dot; xi, rad.
        """
    @property
    def has_xi(self) -> bool:
        """
        an xi has been computed
        """
    @property
    def samples(self) -> int:
        """
        headings held
        """
    @property
    def xi_rad(self) -> float:
        """
        the last xi, rad
        """
class FinishConfig:
    """
    The finish's descent and its contact test.
    """
    def __init__(self, *, descent_mps: typing.SupportsFloat | typing.SupportsIndex = 0.3, contact_height_m: typing.SupportsFloat | typing.SupportsIndex = 0.05, contact_vertical_mps: typing.SupportsFloat | typing.SupportsIndex = 0.2) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def contact_height_m(self) -> float:
        """
        contact: this close above the deck, m
        """
    @contact_height_m.setter
    def contact_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_vertical_mps(self) -> float:
        """
        contact: slower than this vertically, m/s
        """
    @contact_vertical_mps.setter
    def contact_vertical_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def descent_mps(self) -> float:
        """
        descent rate relative to the deck, m/s
        """
    @descent_mps.setter
    def descent_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DeckSetpoint:
    """
    A setpoint fixed to the deck (NED).
    """
    def __init__(self) -> None:
        ...
    @property
    def acc_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s^2
        """
    @property
    def pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @property
    def vel_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s
        """
class Finish:
    """
    The finish: match the deck, go down to its centre, contact.
    """
    def __init__(self, config: FinishConfig = ...) -> None:
        """
        Raises ConfigError (with .code and .field) on a bad config.
        """
    def contact(self, uav_pos_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], uav_vel_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> bool:
        """
        Contact with the deck, from the UAV's measured position and velocity (NED).
        """
    def start(self, deck: TargetEstimate, uav_pos_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        """
        From the UAV's measured position (NED, m) over the deck.
        """
    def step(self, deck: TargetEstimate, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> DeckSetpoint:
        """
        One cycle: the setpoint going down with the offset shrinking.
        """
    @property
    def config(self) -> FinishConfig:
        """
        the config
        """
    @property
    def down_m(self) -> float:
        """
        the setpoint's height, NED down, m
        """
    @property
    def offset_deck(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        the offset at start, deck frame, m
        """
    @property
    def started(self) -> bool:
        """
        start() has been called
        """
class GoAroundConfig:
    """
    The go-around's retry point and the flight to it.
    """
    def __init__(self, *, theta_des: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, back_m: typing.SupportsFloat | typing.SupportsIndex = 6.0, climb_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, speed_mps: typing.SupportsFloat | typing.SupportsIndex = 3.0, reach_share: typing.SupportsFloat | typing.SupportsIndex = 0.25, min_back_m: typing.SupportsFloat | typing.SupportsIndex = 2.5) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def back_m(self) -> float:
        """
        the retry point's range from the deck, m
        """
    @back_m.setter
    def back_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def climb_m(self) -> float:
        """
        its least height above the deck, m
        """
    @climb_m.setter
    def climb_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_back_m(self) -> float:
        """
        the retry point's range on a tight turn at least, m
        """
    @min_back_m.setter
    def min_back_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_share(self) -> float:
        """
        riding at the retry point asks at most this share of the autopilot's reach beyond the deck's
        """
    @reach_share.setter
    def reach_share(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        horizontal speed relative to the deck at most, m/s
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_des(self) -> float:
        """
        desired LOS elevation, rad
        """
    @theta_des.setter
    def theta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t, rad
        """
    @zeta_des.setter
    def zeta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StopReason:
    """
    Why a simulation stopped.
    
    Members:
    
      Running
    
      Touchdown
    
      TimeLimit
    
      GuidanceError
    
      BelowDeck
    """
    BelowDeck: typing.ClassVar[StopReason]
    GuidanceError: typing.ClassVar[StopReason]
    Running: typing.ClassVar[StopReason]
    TimeLimit: typing.ClassVar[StopReason]
    Touchdown: typing.ClassVar[StopReason]
    __members__: typing.ClassVar[dict[str, StopReason]]
    @typing.overload
    def __eq__(self, other: StopReason) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: StopReason) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SimConfig:
    """
    Everything a simulation is built from (paper Section IV start by default).
    """
    def __init__(self, *, guidance: GuidanceConfig = ..., target: TargetMotion = ..., r_xy0_m: typing.SupportsFloat | typing.SupportsIndex = 100.0, r_z0_m: typing.SupportsFloat | typing.SupportsIndex = -173.20508075688772, psi0_rad: typing.SupportsFloat | typing.SupportsIndex = -1.0471975511965976, v_p0_mps: typing.SupportsFloat | typing.SupportsIndex = 5.0, alpha_p0_rad: typing.SupportsFloat | typing.SupportsIndex = -1.0471975511965976, gamma0_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, control_period_s: typing.SupportsFloat | typing.SupportsIndex = 0.016666666666666666, substeps: typing.SupportsInt | typing.SupportsIndex = 1, t_max_s: typing.SupportsFloat | typing.SupportsIndex = 300.0, touchdown_r_xy_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, touchdown_r_z_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, record: bool = True) -> None:
        ...
    @property
    def alpha_p0_rad(self) -> float:
        """
        initial UAV heading, rad
        """
    @alpha_p0_rad.setter
    def alpha_p0_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def control_period_s(self) -> float:
        """
        guidance period, s
        """
    @control_period_s.setter
    def control_period_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma0_rad(self) -> float:
        """
        initial flight-path angle, rad
        """
    @gamma0_rad.setter
    def gamma0_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def guidance(self) -> GuidanceConfig:
        """
        the guidance config
        """
    @guidance.setter
    def guidance(self, arg0: GuidanceConfig) -> None:
        ...
    @property
    def psi0_rad(self) -> float:
        """
        initial LOS azimuth, rad
        """
    @psi0_rad.setter
    def psi0_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_xy0_m(self) -> float:
        """
        initial horizontal range, m
        """
    @r_xy0_m.setter
    def r_xy0_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_z0_m(self) -> float:
        """
        initial vehicle minus UAV height, m
        """
    @r_z0_m.setter
    def r_z0_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def record(self) -> bool:
        """
        keep a sample per period
        """
    @record.setter
    def record(self, arg0: bool) -> None:
        ...
    @property
    def substeps(self) -> int:
        """
        RK4 steps per period
        """
    @substeps.setter
    def substeps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_max_s(self) -> float:
        """
        time limit, s
        """
    @t_max_s.setter
    def t_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target(self) -> TargetMotion:
        """
        the vehicle's motion model
        """
    @target.setter
    def target(self, arg0: TargetMotion) -> None:
        ...
    @property
    def touchdown_r_xy_m(self) -> float:
        """
        touchdown r_xy, m
        """
    @touchdown_r_xy_m.setter
    def touchdown_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_z_m(self) -> float:
        """
        touchdown |r_z|, m
        """
    @touchdown_r_z_m.setter
    def touchdown_r_z_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p0_mps(self) -> float:
        """
        initial UAV speed, m/s
        """
    @v_p0_mps.setter
    def v_p0_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Summary:
    """
    What a run came to.
    """
    @property
    def alpha_error_rad(self) -> float:
        """
        wrap(alpha_p - alpha_t) at the stop
        """
    @property
    def alpha_p_dot_abs_max(self) -> float:
        """
        largest |alpha_p_dot|, rad/s
        """
    @property
    def final_kinematics(self) -> Kinematics:
        """
        its kinematics
        """
    @property
    def final_state(self) -> EngagementState:
        """
        engagement state at the stop
        """
    @property
    def gamma_dot_abs_max(self) -> float:
        """
        largest |gamma_dot|, rad/s
        """
    @property
    def guidance_status(self) -> Result:
        """
        the last guidance Result
        """
    @property
    def phase_switch_time_s(self) -> float:
        """
        phase 2 began, s (-1: never)
        """
    @property
    def reason(self) -> StopReason:
        """
        StopReason
        """
    @property
    def stage_switch_times_s(self) -> list[float]:
        """
        new stages began, s
        """
    @property
    def steps(self) -> int:
        """
        control periods run
        """
    @property
    def time_s(self) -> float:
        """
        time at the stop, s
        """
    @property
    def v_p_dot_abs_max(self) -> float:
        """
        largest |v_p_dot|, m/s^2
        """
    @property
    def v_p_max_mps(self) -> float:
        """
        largest UAV speed, m/s
        """
    @property
    def zeta_error_rad(self) -> float:
        """
        wrap(psi - alpha_t - zeta_des) at the stop
        """
class Simulator:
    """
    The point-mass engagement simulator (Sections IV-V).
    """
    def __init__(self, config: SimConfig) -> None:
        """
        Raises ConfigError (with .field) on an invalid config.
        """
    def records(self) -> dict:
        """
        The recorded samples as a dict of numpy arrays, one row per control period.
        """
    def run(self) -> StopReason:
        """
        Runs to a stop (without the GIL; a KeyboardInterrupt between chunks of 20,000 control periods).
        """
    def step(self) -> StopReason:
        """
        One control period; returns the StopReason (Running while it goes on).
        """
    @property
    def config(self) -> SimConfig:
        """
        the config
        """
    @property
    def summary(self) -> Summary:
        """
        the summary so far
        """
    @property
    def time_s(self) -> float:
        """
        current time, s
        """
class LandingState:
    """
    The landing controller's state.
    
    Members:
    
      Idle : not engaged yet
    
      Approach : the paper's guidance
    
      FinalApproach : the deck-fixed line to the touchdown box
    
      Finish : matching the deck, going down onto it
    
      GoAround : flying back out to the retry point
    
      Hold : holding position while the vehicle's data is stale
    
      Done : contact: disarm
    
      Aborted : given up: brake and hand back
    """
    Aborted: typing.ClassVar[LandingState]
    Approach: typing.ClassVar[LandingState]
    Done: typing.ClassVar[LandingState]
    FinalApproach: typing.ClassVar[LandingState]
    Finish: typing.ClassVar[LandingState]
    GoAround: typing.ClassVar[LandingState]
    Hold: typing.ClassVar[LandingState]
    Idle: typing.ClassVar[LandingState]
    __members__: typing.ClassVar[dict[str, LandingState]]
    @typing.overload
    def __eq__(self, other: LandingState) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: LandingState) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class LandingReason:
    """
    Why the landing controller's last transition happened.
    
    Members:
    
      None_
    
      Engaged
    
      FinalApproachRange
    
      TouchdownBox
    
      Contact
    
      AnglesOffAt1m
    
      TooFastAtBox
    
      RangeGrewAfterSwitch
    
      LowAndWide
    
      LostLine
    
      FinishTimeout
    
      Retry
    
      RetriesUsedUp
    
      GoAroundTimeout
    
      TargetStale
    
      TargetBack
    
      TargetTimeout
    
      Resumed
    
      SetpointRefused
    
      RangeGrowth
    
      ReseedStorm
    
      EstimateFailed
    """
    AnglesOffAt1m: typing.ClassVar[LandingReason]
    Contact: typing.ClassVar[LandingReason]
    Engaged: typing.ClassVar[LandingReason]
    EstimateFailed: typing.ClassVar[LandingReason]
    FinalApproachRange: typing.ClassVar[LandingReason]
    FinishTimeout: typing.ClassVar[LandingReason]
    GoAroundTimeout: typing.ClassVar[LandingReason]
    LostLine: typing.ClassVar[LandingReason]
    LowAndWide: typing.ClassVar[LandingReason]
    None_: typing.ClassVar[LandingReason]
    RangeGrewAfterSwitch: typing.ClassVar[LandingReason]
    RangeGrowth: typing.ClassVar[LandingReason]
    ReseedStorm: typing.ClassVar[LandingReason]
    Resumed: typing.ClassVar[LandingReason]
    RetriesUsedUp: typing.ClassVar[LandingReason]
    Retry: typing.ClassVar[LandingReason]
    SetpointRefused: typing.ClassVar[LandingReason]
    TargetBack: typing.ClassVar[LandingReason]
    TargetStale: typing.ClassVar[LandingReason]
    TargetTimeout: typing.ClassVar[LandingReason]
    TooFastAtBox: typing.ClassVar[LandingReason]
    TouchdownBox: typing.ClassVar[LandingReason]
    __members__: typing.ClassVar[dict[str, LandingReason]]
    @typing.overload
    def __eq__(self, other: LandingReason) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: LandingReason) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SetpointKind:
    """
    What the caller sends this cycle.
    
    Members:
    
      None_ : nothing (Idle, Done, Aborted)
    
      Velocity : velocity + acceleration
    
      PositionVelocity : position + velocity + acceleration
    
      Brake : hold pos_ned, velocity and acceleration zero
    """
    Brake: typing.ClassVar[SetpointKind]
    None_: typing.ClassVar[SetpointKind]
    PositionVelocity: typing.ClassVar[SetpointKind]
    Velocity: typing.ClassVar[SetpointKind]
    __members__: typing.ClassVar[dict[str, SetpointKind]]
    @typing.overload
    def __eq__(self, other: SetpointKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SetpointKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Refusal:
    """
    Why the landing controller refused a setpoint.
    
    Members:
    
      None_
    
      Law : the guidance refused the state (command.status)
    
      NonFinite
    
      HorizontalSpeed : past max_speed_mps
    
      VerticalSpeed : past max_vertical_mps
    
      Acceleration : past max_accel_mps2
    """
    Acceleration: typing.ClassVar[Refusal]
    HorizontalSpeed: typing.ClassVar[Refusal]
    Law: typing.ClassVar[Refusal]
    NonFinite: typing.ClassVar[Refusal]
    None_: typing.ClassVar[Refusal]
    VerticalSpeed: typing.ClassVar[Refusal]
    __members__: typing.ClassVar[dict[str, Refusal]]
    @typing.overload
    def __eq__(self, other: Refusal) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Refusal) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class LandingEvent:
    """
    Bits of LandingOutput.events.
    
    Members:
    
      Reseeded : the reference was re-seeded from the measured state
    
      FinalHold : the final approach's hold gate changed (line.hold)
    
      Refused : a setpoint was refused (refusal): braking
    
      At1m : r_xy fell below 1 m: the approach angles were judged
    
      LawStepped : the guidance ran (command and law_state valid)
    """
    At1m: typing.ClassVar[LandingEvent]
    FinalHold: typing.ClassVar[LandingEvent]
    LawStepped: typing.ClassVar[LandingEvent]
    Refused: typing.ClassVar[LandingEvent]
    Reseeded: typing.ClassVar[LandingEvent]
    __members__: typing.ClassVar[dict[str, LandingEvent]]
    @typing.overload
    def __and__(self, other: LandingEvent) -> int:
        ...
    @typing.overload
    def __and__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    @typing.overload
    def __eq__(self, other: LandingEvent) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    @typing.overload
    def __ge__(self, other: LandingEvent) -> bool:
        ...
    @typing.overload
    def __ge__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    @typing.overload
    def __gt__(self, other: LandingEvent) -> bool:
        ...
    @typing.overload
    def __gt__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __invert__(self) -> typing.Any:
        ...
    @typing.overload
    def __le__(self, other: LandingEvent) -> bool:
        ...
    @typing.overload
    def __le__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def __lt__(self, other: LandingEvent) -> bool:
        ...
    @typing.overload
    def __lt__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: LandingEvent) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    @typing.overload
    def __or__(self, other: LandingEvent) -> int:
        ...
    @typing.overload
    def __or__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    @typing.overload
    def __rand__(self, other: LandingEvent) -> int:
        ...
    @typing.overload
    def __rand__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @typing.overload
    def __ror__(self, other: LandingEvent) -> int:
        ...
    @typing.overload
    def __ror__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    @typing.overload
    def __rxor__(self, other: LandingEvent) -> int:
        ...
    @typing.overload
    def __rxor__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @typing.overload
    def __xor__(self, other: LandingEvent) -> int:
        ...
    @typing.overload
    def __xor__(self, other: typing.SupportsInt | typing.SupportsIndex) -> int:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class LandingConfig:
    """
    Everything the landing controller is built from; keyword arguments set any field. The sub-configs' theta_des, zeta_des, r_switch_m and touchdown box are the controller's own (set from guidance and touchdown_r_*_m).
    """
    estimator: TargetEstimatorConfig
    final_approach: FinalApproachConfig
    finish: FinishConfig
    go_around: GoAroundConfig
    guidance: GuidanceConfig
    xi: XiPredictorConfig
    def __init__(self, **kwargs) -> None:
        """
        Defaults are the bridge's; keyword arguments set fields.
        """
    def __repr__(self) -> str:
        ...
    @property
    def control_period_s(self) -> float:
        """
        the rate integration's step, s
        """
    @control_period_s.setter
    def control_period_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def engage_speed_mps(self) -> float:
        """
        the reference's least speed at a seed, m/s
        """
    @engage_speed_mps.setter
    def engage_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_approach_m(self) -> float:
        """
        the final approach below this r_xy (0: none), m
        """
    @final_approach_m.setter
    def final_approach_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_lost_m(self) -> float:
        """
        the final approach lost past this from its point, m
        """
    @final_lost_m.setter
    def final_lost_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_track_kp(self) -> float:
        """
        Velocity setpoints' pull toward the line's point, 1/s
        """
    @final_track_kp.setter
    def final_track_kp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def finish_timeout_s(self) -> float:
        """
        no contact within this of the box: go around, s
        """
    @finish_timeout_s.setter
    def finish_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_angle_rad(self) -> float:
        """
        approach angle errors at r_xy = 1 m above this: go around, rad
        """
    @go_around_angle_rad.setter
    def go_around_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_height_m(self) -> float:
        """
        lower than this above the deck while wide: go around, m
        """
    @go_around_height_m.setter
    def go_around_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_r_xy_m(self) -> float:
        """
        wide: farther than this (x max(1, 1/tan(theta_des))), m
        """
    @go_around_r_xy_m.setter
    def go_around_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_timeout_s(self) -> float:
        """
        the retry point within this, s
        """
    @go_around_timeout_s.setter
    def go_around_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def law_position_reference(self) -> bool:
        """
        the law's UAV position: the reference's (else the measured)
        """
    @law_position_reference.setter
    def law_position_reference(self, arg0: bool) -> None:
        ...
    @property
    def max_accel_mps2(self) -> float:
        """
        the envelope: acceleration, m/s^2
        """
    @max_accel_mps2.setter
    def max_accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed_mps(self) -> float:
        """
        the envelope: horizontal speed, m/s
        """
    @max_speed_mps.setter
    def max_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_touchdown_speed_mps(self) -> float:
        """
        relative speed at the box above this: go around, m/s
        """
    @max_touchdown_speed_mps.setter
    def max_touchdown_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_vertical_mps(self) -> float:
        """
        the envelope: vertical speed, m/s
        """
    @max_vertical_mps.setter
    def max_vertical_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phase2_max_r_xy_m(self) -> float:
        """
        r_xy past this after the phase switch: go around, m
        """
    @phase2_max_r_xy_m.setter
    def phase2_max_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_growth_m(self) -> float:
        """
        the range grown this far past its least: abort, m
        """
    @range_growth_m.setter
    def range_growth_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_xy_mps2(self) -> float:
        """
        the law's horizontal acceleration within this, m/s^2
        """
    @reach_xy_mps2.setter
    def reach_xy_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_z_mps2(self) -> float:
        """
        the law's vertical acceleration within this, m/s^2
        """
    @reach_z_mps2.setter
    def reach_z_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def refuse_timeout_s(self) -> float:
        """
        refused setpoints for this long: abort, s
        """
    @refuse_timeout_s.setter
    def refuse_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reseed_m(self) -> float:
        """
        re-seed when the reference is this far from the UAV, m
        """
    @reseed_m.setter
    def reseed_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reseed_storm(self) -> int:
        """
        this many re-seeds within reseed_storm_s: abort (0: off)
        """
    @reseed_storm.setter
    def reseed_storm(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reseed_storm_s(self) -> float:
        """
        s
        """
    @reseed_storm_s.setter
    def reseed_storm_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def retries(self) -> int:
        """
        go-arounds that retry
        """
    @retries.setter
    def retries(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def retry_on_line(self) -> bool:
        """
        a retry flies the final approach from the retry point (else the guidance again)
        """
    @retry_on_line.setter
    def retry_on_line(self, arg0: bool) -> None:
        ...
    @property
    def retry_speed_mps(self) -> float:
        """
        the final approach's closing speed from the retry point, m/s
        """
    @retry_speed_mps.setter
    def retry_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def send_position(self) -> bool:
        """
        PositionVelocity setpoints throughout (else Velocity)
        """
    @send_position.setter
    def send_position(self, arg0: bool) -> None:
        ...
    @property
    def stale_target_s(self) -> float:
        """
        no fix for this long: hold, s
        """
    @stale_target_s.setter
    def stale_target_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_timeout_s(self) -> float:
        """
        and abort when it goes on this long, s
        """
    @target_timeout_s.setter
    def target_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_xy_m(self) -> float:
        """
        the touchdown box's r_xy, m
        """
    @touchdown_r_xy_m.setter
    def touchdown_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_z_m(self) -> float:
        """
        the touchdown box's |r_z|, m
        """
    @touchdown_r_z_m.setter
    def touchdown_r_z_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_lead(self) -> bool:
        """
        the UAV's measurement brought to the cycle's time
        """
    @uav_lead.setter
    def uav_lead(self, arg0: bool) -> None:
        ...
    @property
    def xi_follows_target(self) -> bool:
        """
        phase 1's xi from the XiPredictor
        """
    @xi_follows_target.setter
    def xi_follows_target(self, arg0: bool) -> None:
        ...
class UavMeasurement:
    """
    The UAV's measurement for one cycle (local NED).
    """
    def __init__(self, *, t_s: typing.SupportsFloat | typing.SupportsIndex, pos_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], vel_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], age_s: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    @property
    def age_s(self) -> float:
        """
        how old they are at t_s, s
        """
    @age_s.setter
    def age_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @pos_ned.setter
    def pos_ned(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def t_s(self) -> float:
        """
        the cycle's time, s
        """
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def vel_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s
        """
    @vel_ned.setter
    def vel_ned(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class TouchdownSummary:
    """
    The touchdown figures at the box, on the measured state.
    """
    def as_dict(self) -> dict:
        """
        The fields of `landguide simulate --json` (the bridge's summary), as a dict ({} before the box).
        """
    @property
    def box_deck_pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @property
    def box_t_s(self) -> float:
        """
        the caller's clock at the box, s
        """
    @property
    def box_uav_pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @property
    def relative_speed_mps(self) -> float:
        """
        m/s
        """
    @property
    def theta_rad(self) -> float:
        """
        rad
        """
    @property
    def valid(self) -> bool:
        """
        the box has been met
        """
    @property
    def zeta_error_rad(self) -> float:
        """
        rad
        """
class LandingTransition:
    """
    One transition of the landing controller.
    """
    @property
    def reason(self) -> LandingReason:
        """
        why
        """
    @property
    def state(self) -> LandingState:
        """
        the state entered
        """
    @property
    def text(self) -> str:
        """
        why, in words with its figures
        """
class LandingOutput:
    """
    One cycle of the landing controller.
    """
    def __init__(self) -> None:
        ...
    @property
    def acc_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s^2
        """
    @property
    def command(self) -> Command:
        """
        the law's command (events & LawStepped)
        """
    @property
    def deck(self) -> TargetEstimate:
        """
        the vehicle's estimate
        """
    @property
    def elapsed_s(self) -> float:
        """
        since engage, s
        """
    @property
    def events(self) -> int:
        """
        LandingEvent bits
        """
    @property
    def has_line(self) -> bool:
        """
        the final approach stepped
        """
    @property
    def kind(self) -> SetpointKind:
        """
        what to send
        """
    @property
    def law_state(self) -> EngagementState:
        """
        what the law saw (events & LawStepped)
        """
    @property
    def line(self) -> LineSetpoint:
        """
        the final approach's setpoint and loop (has_line)
        """
    @property
    def measured(self) -> EngagementState:
        """
        the engagement on the measured UAV state
        """
    @property
    def pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @property
    def reason(self) -> LandingReason:
        """
        the last transition's
        """
    @property
    def reference(self) -> VelocitySetpoint:
        """
        the reference after the cycle
        """
    @property
    def reference_pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m
        """
    @property
    def refusal(self) -> Refusal:
        """
        why a setpoint was refused (events & Refused)
        """
    @property
    def state(self) -> LandingState:
        ...
    @property
    def target_age_s(self) -> float:
        """
        since the newest fix was taken, s
        """
    @property
    def text(self) -> str:
        """
        the last transition's, in words
        """
    @property
    def transitioned(self) -> bool:
        """
        the state changed this cycle
        """
    @property
    def transitions(self) -> list[LandingTransition]:
        """
        this cycle's transitions, in order
        """
    @property
    def vel_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s
        """
class LandingController:
    """
    The whole landing: estimator, approach, final approach, finish, go-around, hold.
    """
    def __init__(self, config: LandingConfig | None = None) -> None:
        """
        None: LandingConfig()'s defaults. Raises ConfigError (with .code and .field) on a bad config.
        """
    def add_fix(self, received_s: typing.SupportsFloat | typing.SupportsIndex, north_m: typing.SupportsFloat | typing.SupportsIndex, east_m: typing.SupportsFloat | typing.SupportsIndex, vel_ne_mps: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(2)"] | None = None, heading_rad: typing.SupportsFloat | typing.SupportsIndex | None = None, age_s: typing.SupportsFloat | typing.SupportsIndex | None = None) -> FixVerdict:
        """
        One vehicle fix, as TargetEstimator.update; returns its FixVerdict.
        """
    def engage(self, uav: UavMeasurement) -> None:
        """
        Starts the landing where the UAV is. RuntimeError without an estimate of the vehicle.
        """
    def resume(self, uav: UavMeasurement) -> None:
        """
        A new engagement after the caller's outage: Approach, reason Resumed.
        """
    def set_reach(self, reach_xy_mps2: typing.SupportsFloat | typing.SupportsIndex, reach_z_mps2: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        The autopilot's acceleration limits for the law.
        """
    def step(self, uav: UavMeasurement) -> LandingOutput:
        """
        One cycle: the setpoint to send and the state.
        """
    @property
    def at_1m_t_s(self) -> float:
        """
        when, the caller's clock, s
        """
    @property
    def at_1m_uav_pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        where, m
        """
    @property
    def config(self) -> LandingConfig:
        """
        the config (the owned fields set)
        """
    @property
    def estimator(self) -> TargetEstimator:
        """
        the vehicle's EKF
        """
    @property
    def final_approach(self) -> FinalApproach:
        """
        the final approach
        """
    @property
    def go_arounds(self) -> int:
        ...
    @property
    def guidance(self) -> Guidance:
        """
        the guidance in force
        """
    @property
    def has_at_1m(self) -> bool:
        """
        the approach angles at 1 m were judged
        """
    @property
    def reason(self) -> LandingReason:
        ...
    @property
    def reseeds(self) -> int:
        ...
    @property
    def start_s(self) -> float:
        """
        when engaged, s
        """
    @property
    def state(self) -> LandingState:
        ...
    @property
    def summary(self) -> TouchdownSummary:
        """
        the touchdown figures (valid once at the box)
        """
class AutopilotConfig:
    """
    ArduCopter's GUIDED position controller and SITL's airframe, as firmware_sim has them (parameter names in the fields' docs); keyword arguments set any field.
    """
    def __init__(self, **kwargs) -> None:
        """
        Defaults are firmware_sim's (ArduCopter 4.8 SITL's).
        """
    @property
    def air_density_kgm3(self) -> float:
        """
        rho of the body drag
        """
    @air_density_kgm3.setter
    def air_density_kgm3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angle_max_rad(self) -> float:
        """
        ANGLE_MAX [ATC_ANGLE_MAX]: the lean-angle limit, rad
        """
    @angle_max_rad.setter
    def angle_max_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def atc_accel_max_radss(self) -> float:
        """
        ATC_ACCEL_R_MAX (110000 cdeg/s^2), rad/s^2
        """
    @atc_accel_max_radss.setter
    def atc_accel_max_radss(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def atc_input_tc_s(self) -> float:
        """
        ATC_INPUT_TC: the attitude command model's time constant
        """
    @atc_input_tc_s.setter
    def atc_input_tc_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def guid_no_position_xy(self) -> bool:
        """
        GUID_OPTIONS bit 4: no horizontal position correction of velocities
        """
    @guid_no_position_xy.setter
    def guid_no_position_xy(self, arg0: bool) -> None:
        ...
    @property
    def guid_no_velocity_xy(self) -> bool:
        """
        GUID_OPTIONS bit 5: no horizontal velocity correction either
        """
    @guid_no_velocity_xy.setter
    def guid_no_velocity_xy(self, arg0: bool) -> None:
        ...
    @property
    def guid_timeout_s(self) -> float:
        """
        GUID_TIMEOUT: a setpoint older than this is stopped (at least 0.1 s)
        """
    @guid_timeout_s.setter
    def guid_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mot_thst_expo(self) -> float:
        """
        MOT_THST_EXPO: the thrust curve (1 - e) t + e t^2
        """
    @mot_thst_expo.setter
    def mot_thst_expo(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mot_thst_hover(self) -> float:
        """
        MOT_THST_HOVER: SITL's copter's hover throttle
        """
    @mot_thst_hover.setter
    def mot_thst_hover(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_acc_z_filt_hz(self) -> float:
        """
        its error filter, Hz
        """
    @psc_acc_z_filt_hz.setter
    def psc_acc_z_filt_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_acc_z_i(self) -> float:
        """
        PSC_ACCZ_I x 0.1 [PSC_D_ACC_I]: throttle per m/s^2 s
        """
    @psc_acc_z_i.setter
    def psc_acc_z_i(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_acc_z_imax(self) -> float:
        """
        its I term's limit (at least the hover throttle), throttle
        """
    @psc_acc_z_imax.setter
    def psc_acc_z_imax(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_acc_z_p(self) -> float:
        """
        PSC_ACCZ_P x 0.1 [PSC_D_ACC_P]: throttle per m/s^2
        """
    @psc_acc_z_p.setter
    def psc_acc_z_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_jerk_xy_mps3(self) -> float:
        """
        PSC_JERK_XY [PSC_JERK_NE]
        """
    @psc_jerk_xy_mps3.setter
    def psc_jerk_xy_mps3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_jerk_z_mps3(self) -> float:
        """
        PSC_JERK_Z [PSC_JERK_D]
        """
    @psc_jerk_z_mps3.setter
    def psc_jerk_z_mps3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_pos_xy_p(self) -> float:
        """
        PSC_POSXY_P [PSC_NE_POS_P], 1/s
        """
    @psc_pos_xy_p.setter
    def psc_pos_xy_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_pos_z_p(self) -> float:
        """
        PSC_POSZ_P [PSC_D_POS_P], 1/s
        """
    @psc_pos_z_p.setter
    def psc_pos_z_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_d(self) -> float:
        """
        PSC_VELXY_D [PSC_NE_VEL_D]
        """
    @psc_vel_xy_d.setter
    def psc_vel_xy_d(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_filt_hz(self) -> float:
        """
        the velocity PID's error and derivative filters, Hz
        """
    @psc_vel_xy_filt_hz.setter
    def psc_vel_xy_filt_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_i(self) -> float:
        """
        PSC_VELXY_I [PSC_NE_VEL_I], 1/s^2
        """
    @psc_vel_xy_i.setter
    def psc_vel_xy_i(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_imax_mps2(self) -> float:
        """
        PSC_VELXY_IMAX [PSC_NE_VEL_IMAX] (1000 cm/s^2)
        """
    @psc_vel_xy_imax_mps2.setter
    def psc_vel_xy_imax_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_p(self) -> float:
        """
        PSC_VELXY_P [PSC_NE_VEL_P], 1/s
        """
    @psc_vel_xy_p.setter
    def psc_vel_xy_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_z_filt_hz(self) -> float:
        """
        its error filter, Hz
        """
    @psc_vel_z_filt_hz.setter
    def psc_vel_z_filt_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_z_p(self) -> float:
        """
        PSC_VELZ_P [PSC_D_VEL_P], 1/s
        """
    @psc_vel_z_p.setter
    def psc_vel_z_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_att_tc_s(self) -> float:
        """
        SIM_ATT_TC: the tilt's lag behind the attitude target
        """
    @sim_att_tc_s.setter
    def sim_att_tc_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_drag_bcoef_kgm2(self) -> float:
        """
        SIM_DRAG_BCOEF: body drag's ballistic coefficient (0: none), kg/m^2
        """
    @sim_drag_bcoef_kgm2.setter
    def sim_drag_bcoef_kgm2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_drag_mcoef_per_s(self) -> float:
        """
        SIM_DRAG_MCOEF: rotor momentum drag, 1/s
        """
    @sim_drag_mcoef_per_s.setter
    def sim_drag_mcoef_per_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_thr_tc_s(self) -> float:
        """
        SIM_THR_TC: the thrust's lag behind the throttle
        """
    @sim_thr_tc_s.setter
    def sim_thr_tc_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wind_east_mps(self) -> float:
        ...
    @wind_east_mps.setter
    def wind_east_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wind_north_mps(self) -> float:
        """
        the wind's velocity (where it blows to), m/s
        """
    @wind_north_mps.setter
    def wind_north_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_accel_mps2(self) -> float:
        """
        WPNAV_ACCEL [WP_ACC]: horizontal shaping's acceleration
        """
    @wp_accel_mps2.setter
    def wp_accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_accel_z_mps2(self) -> float:
        """
        WPNAV_ACCEL_Z [WP_ACC_Z]: vertical shaping's acceleration
        """
    @wp_accel_z_mps2.setter
    def wp_accel_z_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_speed_dn_mps(self) -> float:
        """
        WPNAV_SPEED_DN [WP_SPD_DN]
        """
    @wp_speed_dn_mps.setter
    def wp_speed_dn_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_speed_mps(self) -> float:
        """
        WPNAV_SPEED [WP_SPD]: horizontal speed of the position correction
        """
    @wp_speed_mps.setter
    def wp_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_speed_up_mps(self) -> float:
        """
        WPNAV_SPEED_UP [WP_SPD_UP]
        """
    @wp_speed_up_mps.setter
    def wp_speed_up_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LandingSimStop:
    """
    Why a LandingSim run stopped.
    
    Members:
    
      Running
    
      Landed : the controller is Done (contact)
    
      Aborted : the controller gave up
    
      TimeLimit
    
      BelowDeck : the UAV went below the deck's height off the deck
    
      ContactMissed : on the deck without the controller's Done
    
      ControllerError
    
      InvalidConfig
    """
    Aborted: typing.ClassVar[LandingSimStop]
    BelowDeck: typing.ClassVar[LandingSimStop]
    ContactMissed: typing.ClassVar[LandingSimStop]
    ControllerError: typing.ClassVar[LandingSimStop]
    InvalidConfig: typing.ClassVar[LandingSimStop]
    Landed: typing.ClassVar[LandingSimStop]
    Running: typing.ClassVar[LandingSimStop]
    TimeLimit: typing.ClassVar[LandingSimStop]
    __members__: typing.ClassVar[dict[str, LandingSimStop]]
    @typing.overload
    def __eq__(self, other: LandingSimStop) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: LandingSimStop) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class LandingSimConfig:
    """
    A closed-loop landing: the controller, the autopilot model, the vehicle, the links; keyword arguments set any field.
    """
    def __init__(self, **kwargs) -> None:
        """
        Defaults: the bridge's landing, firmware_sim's autopilot, links of SITL's order.
        """
    @property
    def autopilot(self) -> AutopilotConfig:
        """
        the autopilot and airframe
        """
    @autopilot.setter
    def autopilot(self, arg0: AutopilotConfig) -> None:
        ...
    @property
    def autopilot_reach(self) -> bool:
        """
        the law's accelerations within the autopilot's (the bridge's read_reach)
        """
    @autopilot_reach.setter
    def autopilot_reach(self, arg0: bool) -> None:
        ...
    @property
    def below_deck_m(self) -> float:
        """
        a UAV this far below the deck's height (off the deck): stopped, m
        """
    @below_deck_m.setter
    def below_deck_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_timeout_s(self) -> float:
        """
        on the deck this long without the controller's Done: stopped, s
        """
    @contact_timeout_s.setter
    def contact_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def control_rate_hz(self) -> float:
        """
        the controller's rate, Hz
        """
    @control_rate_hz.setter
    def control_rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def controller(self) -> LandingConfig:
        """
        the landing (its control_period_s is set from control_rate_hz)
        """
    @controller.setter
    def controller(self, arg0: LandingConfig) -> None:
        ...
    @property
    def deck_size_m(self) -> float:
        """
        the deck's side (firmware_sim's SIM_SHIP_DSIZE), m
        """
    @deck_size_m.setter
    def deck_size_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_heading(self) -> bool:
        """
        ... and heading
        """
    @fix_heading.setter
    def fix_heading(self, arg0: bool) -> None:
        ...
    @property
    def fix_heading_sigma_rad(self) -> float:
        """
        heading, rad
        """
    @fix_heading_sigma_rad.setter
    def fix_heading_sigma_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_latency_s(self) -> float:
        """
        from a fix's time to its reception, s
        """
    @fix_latency_s.setter
    def fix_latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_pos_sigma_m(self) -> float:
        """
        position (each axis), m
        """
    @fix_pos_sigma_m.setter
    def fix_pos_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_rate_hz(self) -> float:
        """
        the vehicle's fixes, Hz
        """
    @fix_rate_hz.setter
    def fix_rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_vel_sigma_mps(self) -> float:
        """
        velocity (each axis), m/s
        """
    @fix_vel_sigma_mps.setter
    def fix_vel_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_velocity(self) -> bool:
        """
        fixes carry the vehicle's velocity ...
        """
    @fix_velocity.setter
    def fix_velocity(self, arg0: bool) -> None:
        ...
    @property
    def physics_dt_s(self) -> float:
        """
        the autopilot model's and the vehicle's step, s (firmware_sim's)
        """
    @physics_dt_s.setter
    def physics_dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        the noise's
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_max_s(self) -> float:
        """
        the run's time limit, s
        """
    @t_max_s.setter
    def t_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target(self) -> TargetMotion:
        """
        the vehicle's motion
        """
    @target.setter
    def target(self, arg0: TargetMotion) -> None:
        ...
    @property
    def target_east_m(self) -> float:
        ...
    @target_east_m.setter
    def target_east_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_north_m(self) -> float:
        """
        its start, m
        """
    @target_north_m.setter
    def target_north_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_latency_s(self) -> float:
        """
        from its time to its reception, s
        """
    @uav_latency_s.setter
    def uav_latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the UAV's start, m
        """
    @uav_pos_ned.setter
    def uav_pos_ned(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def uav_pos_sigma_m(self) -> float:
        """
        its 1-sigma noise: position (each axis), m
        """
    @uav_pos_sigma_m.setter
    def uav_pos_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_rate_hz(self) -> float:
        """
        the UAV's telemetry, Hz (LOCAL_POSITION_NED)
        """
    @uav_rate_hz.setter
    def uav_rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_vel_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s
        """
    @uav_vel_ned.setter
    def uav_vel_ned(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def uav_vel_sigma_mps(self) -> float:
        """
        velocity (each axis), m/s
        """
    @uav_vel_sigma_mps.setter
    def uav_vel_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LandingSimResult:
    """
    What a closed-loop landing came to.
    """
    @property
    def box_height_m(self) -> float:
        ...
    @property
    def box_r_xy_m(self) -> float:
        ...
    @property
    def box_relative_speed_mps(self) -> float:
        ...
    @property
    def box_relative_vertical_speed_mps(self) -> float:
        ...
    @property
    def box_t_s(self) -> float:
        ...
    @property
    def box_theta_error_rad(self) -> float:
        ...
    @property
    def box_theta_rad(self) -> float:
        ...
    @property
    def box_valid(self) -> bool:
        ...
    @property
    def box_zeta_error_rad(self) -> float:
        ...
    @property
    def contact_offset_m(self) -> float:
        ...
    @property
    def contact_relative_speed_mps(self) -> float:
        ...
    @property
    def contact_t_s(self) -> float:
        ...
    @property
    def contact_valid(self) -> bool:
        ...
    @property
    def contact_vertical_speed_mps(self) -> float:
        ...
    @property
    def control_steps(self) -> int:
        ...
    @property
    def controller_status(self) -> Result:
        ...
    @property
    def done_offset_m(self) -> float:
        ...
    @property
    def done_t_s(self) -> float:
        ...
    @property
    def go_arounds(self) -> int:
        ...
    @property
    def landed(self) -> bool:
        ...
    @property
    def max_speed_mps(self) -> float:
        ...
    @property
    def min_height_m(self) -> float:
        ...
    @property
    def reason(self) -> LandingReason:
        """
        its last transition's
        """
    @property
    def reseeds(self) -> int:
        ...
    @property
    def state(self) -> LandingState:
        """
        the controller's, at the stop
        """
    @property
    def stop(self) -> LandingSimStop:
        ...
    @property
    def summary(self) -> TouchdownSummary:
        ...
    @property
    def time_s(self) -> float:
        ...
    @property
    def transition_count(self) -> int:
        ...
    @property
    def transitions(self) -> list:
        """
        the controller's transitions, (t_s, state, reason, text), the first 32
        """
    @property
    def transitions_total(self) -> int:
        ...
class LandingSim:
    """
    The landing controller flown against the autopilot model (C++).
    """
    def __init__(self, config: LandingSimConfig) -> None:
        """
        Raises ConfigError (with .field) on an invalid config.
        """
    def run(self) -> LandingSimStop:
        """
        Runs to a stop, without the GIL.
        """
    def step(self) -> LandingSimStop:
        """
        One control period; the LandingSimStop (Running while it goes on).
        """
    @property
    def config(self) -> LandingSimConfig:
        """
        the config
        """
    @property
    def output(self) -> LandingOutput:
        """
        the controller's last output
        """
    @property
    def result(self) -> LandingSimResult:
        """
        the result so far
        """
    @property
    def target_state(self) -> TargetState:
        """
        the truth: the vehicle's state
        """
    @property
    def time_s(self) -> float:
        """
        the last controller instant, s
        """
    @property
    def uav_pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the truth: the UAV's position, m
        """
    @property
    def uav_vel_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the truth: its velocity, m/s
        """
def acceleration_ned(setpoint: VelocitySetpoint, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    NED acceleration the rates u produce at the setpoint, m/s^2 (velocity feed-forward).
    """
def advance_target(motion: TargetMotion, state: TargetState, t_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> TargetState:
    """
    Advances the vehicle from t_s by dt_s (RK4).
    """
def approach_bearing(zeta_des_rad: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    The horizontal unit vector from the deck toward the UAV on the approach's line, in the deck's frame.
    """
def check_state(state: EngagementState, guards: SingularityGuards = ...) -> Result:
    """
    Result of checking a state against its domain and the singularity guards.
    """
def deck_frame(deck: TargetEstimate) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
    """
    The deck's frame from an estimate: (rotation deck -> NED (2x2), position, velocity, acceleration (NED)).
    """
def engagement_from_ned(uav_pos_ned_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], uav_velocity: VelocitySetpoint, target_pos_ned_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], v_t_mps: typing.SupportsFloat | typing.SupportsIndex, alpha_t_rad: typing.SupportsFloat | typing.SupportsIndex, target_rates: TargetRates) -> EngagementState:
    """
    The engagement state from NED positions: the one place frames are converted.
    """
def evaluate_law(state: EngagementState, params: LawParams) -> LawOutput:
    """
    One evaluation of the law (check, S, A, B, solve, Algorithm 1). Raises ConfigError (with .code and .field) on invalid params; a bad state is a status.
    """
def evaluate_law_batch(states: numpy.ndarray, params: LawParams) -> dict:
    """
    Evaluates the law at N states, an (N, 11) array of reals in STATE_FIELDS order, without the GIL (ConfigError on invalid params). Returns a dict of arrays: u, u_raw, sliding (N, 3), kinematics (N, 5: r_xy_dot, r_z_dot, psi_dot, theta, r), status (N,) int32 Result codes, flags (N,) uint32.
    """
def go_around_point(config: GoAroundConfig, deck: TargetEstimate, reach_xy_mps2: typing.SupportsFloat | typing.SupportsIndex = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    The retry point (NED, m) for the deck's state and the autopilot's horizontal reach (m/s^2).
    """
def go_around_range(config: GoAroundConfig, deck: TargetEstimate, reach_xy_mps2: typing.SupportsFloat | typing.SupportsIndex = ...) -> float:
    """
    The retry point's horizontal range from the deck for its turn, m (back_m with an infinite reach).
    """
def go_around_step(config: GoAroundConfig, deck: TargetEstimate, uav_pos_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], reach_xy_mps2: typing.SupportsFloat | typing.SupportsIndex = ...) -> tuple[bool, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
    """
    One cycle of the flight to the retry point: (reached, the velocity to send, NED, m/s, the point's acceleration
    to feed forward, NED, m/s^2).
    """
def integrate_rates(setpoint: VelocitySetpoint, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dt_s: typing.SupportsFloat | typing.SupportsIndex, limits: Limits = ...) -> VelocitySetpoint:
    """
    Integrates commanded rates over dt_s (Euler, Section VI), holding Algorithm 1's guards within the period. Raises ValueError on a non-finite or negative dt_s, a non-finite u or setpoint, or a dt_s that overflows.
    """
def k1_sufficient(s1_0: typing.SupportsFloat | typing.SupportsIndex, r_xy0_m: typing.SupportsFloat | typing.SupportsIndex, r_xy_dot0_mps: typing.SupportsFloat | typing.SupportsIndex, k_a: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex, m: typing.SupportsInt | typing.SupportsIndex) -> float:
    """
    Section III-D's sufficient condition on k_1.
    """
def k_equal_time(k1: typing.SupportsFloat | typing.SupportsIndex, s1_0: typing.SupportsFloat | typing.SupportsIndex, si_0: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex, m: typing.SupportsInt | typing.SupportsIndex) -> float:
    """
    Section III-D: k_i = k_1 (|S_i0| / |S_10|)^((m-n)/m), for equal convergence times.
    """
def kinematics(state: EngagementState) -> Kinematics:
    """
    Eqs. (Rxydot), (Rzdot), (psidot), theta and R.
    """
def matrices(state: EngagementState, params: LawParams) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
    """
    (A, B) of A U = B, Eqs. (matrixformA), (matrixformAp), (matrixformB).
    """
def odd_power(s: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex, m: typing.SupportsInt | typing.SupportsIndex) -> float:
    """
    The real odd root sign(s)|s|^(n/m).
    """
def polar_from_velocity_ned(vel_ned_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], fallback_heading_rad: typing.SupportsFloat | typing.SupportsIndex) -> VelocitySetpoint:
    """
    (v_p, alpha_p, gamma) of a NED velocity; the fallback heading when hovering.
    """
def range_time_lower_bound(r_xy0_m: typing.SupportsFloat | typing.SupportsIndex, r_xy_dot0_mps: typing.SupportsFloat | typing.SupportsIndex, k_a: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Eq. (tR1): r_xy0 / (|r_xy_dot0| + k_a r_xy0), s.
    """
def reaching_gain(s0: typing.SupportsFloat | typing.SupportsIndex, time_s: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex, m: typing.SupportsInt | typing.SupportsIndex) -> float:
    """
    The gain that brings s0 to 0 in time_s (inverse of reaching_time).
    """
def reaching_time(s0: typing.SupportsFloat | typing.SupportsIndex, k: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex, m: typing.SupportsInt | typing.SupportsIndex) -> float:
    """
    Eq. (tsliding): time for S to reach 0 from s0 under S_dot = -k S^(n/m), s.
    """
def result_message(result: Result) -> str:
    """
    One-sentence description of a result code.
    """
def select_gains(state0: EngagementState, params: LawParams, factors: GainFactors = ..., r_xy_floor_m: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> Gains:
    """
    Gains selected at a stage's start state by Section III-D.
    """
def sliding_variables(state: EngagementState, params: LawParams) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    S of Eq. (Sdefn), (Sdefn2i) or (Sdefn2ii) by params.surface.
    """
def target_initial(motion: TargetMotion, north_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, east_m: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> TargetState:
    """
    The vehicle's state at t = 0.
    """
def target_rates(motion: TargetMotion, t_s: typing.SupportsFloat | typing.SupportsIndex, v_mps: typing.SupportsFloat | typing.SupportsIndex) -> TargetRates:
    """
    The vehicle's rates at time t_s and speed v_mps.
    """
def turning_frame_to_ned(heading_rad: typing.SupportsFloat | typing.SupportsIndex, w: typing.SupportsFloat | typing.SupportsIndex, w_dot: typing.SupportsFloat | typing.SupportsIndex, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], q_dot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], q_ddot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]]:
    """
    A horizontal point (q, q', q'') in a frame at heading_rad turning at w (w' its rate), in NED relative to the frame's origin: (position, velocity, acceleration).
    """
def validate_autopilot_config(config: AutopilotConfig) -> ConfigCheck:
    """
    Validates an AutopilotConfig; names the first bad field.
    """
def validate_config(config: GuidanceConfig) -> ConfigCheck:
    """
    Validates a config; names the first bad field.
    """
def validate_final_approach_config(config: FinalApproachConfig) -> ConfigCheck:
    """
    Validates a FinalApproachConfig; names the first bad field.
    """
def validate_finish_config(config: FinishConfig) -> ConfigCheck:
    """
    Validates a FinishConfig; names the first bad field.
    """
def validate_go_around_config(config: GoAroundConfig) -> ConfigCheck:
    """
    Validates a GoAroundConfig; names the first bad field.
    """
def validate_landing_config(config: LandingConfig) -> ConfigCheck:
    """
    Validates a LandingConfig; names the first bad field (sub-configs dotted: 'final_approach.shape').
    """
def validate_landing_sim_config(config: LandingSimConfig) -> ConfigCheck:
    """
    Validates a LandingSimConfig; names the first bad field (sub-configs: controller, autopilot, target).
    """
def validate_law_params(params: LawParams) -> ConfigCheck:
    """
    Validates the parameters of a law evaluation; names the first bad field.
    """
def validate_motion(motion: TargetMotion) -> tuple[str, str]:
    """
    (field, message) of the first problem, or ('', '') when valid.
    """
def validate_sim_config(config: SimConfig) -> ConfigCheck:
    """
    Validates a SimConfig; names the field.
    """
def validate_target_estimator_config(config: TargetEstimatorConfig) -> ConfigCheck:
    """
    Validates a TargetEstimatorConfig; names the first bad field.
    """
def validate_xi_predictor_config(config: XiPredictorConfig) -> ConfigCheck:
    """
    Validates an XiPredictorConfig; names the first bad field.
    """
def velocity_ned(setpoint: VelocitySetpoint) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    NED velocity of a setpoint, m/s.
    """
def wrap_angle(angle_rad: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Wraps an angle to (-pi, pi].
    """
STATE_FIELDS: tuple = ('r_xy', 'r_z', 'psi', 'v_p', 'alpha_p', 'gamma', 'v_t', 'alpha_t', 'v_t_dot', 'alpha_t_dot', 'alpha_t_ddot')
__version__: str = '0.1.0'
