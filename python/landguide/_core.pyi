"""
landguide's compiled guidance core (private: use the `landguide` package).
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AutopilotConfig', 'AutopilotModel', 'Camera', 'CameraConfig', 'ChoiceValue', 'Command', 'CommandFlag', 'ConfigCheck', 'DeckSetpoint', 'EngagementState', 'FinalApproach', 'FinalApproachConfig', 'FinalHold', 'Finish', 'FinishConfig', 'FixVerdict', 'GainFactors', 'Gains', 'GnssError', 'GnssErrorConfig', 'GoAroundConfig', 'Guidance', 'GuidanceConfig', 'HoldEvent', 'InitialConditions', 'Kinematics', 'LandingConfig', 'LandingController', 'LandingEvent', 'LandingOutput', 'LandingReason', 'LandingSim', 'LandingSimConfig', 'LandingSimResult', 'LandingSimStop', 'LandingState', 'LandingTransition', 'LawOutput', 'LawParams', 'Limits', 'LineSetpoint', 'MotionKind', 'MotionSegment', 'MultiStageRule', 'Param', 'ParamRange', 'ParamTable', 'ParamType', 'Reach', 'Refusal', 'RelativeMeasurement', 'Result', 'RtkBaseline', 'RtkBaselineConfig', 'STATE_FIELDS', 'Scheme', 'SensorStatus', 'SetpointKind', 'SimConfig', 'Simulator', 'SingularityGuards', 'StopReason', 'Summary', 'Surface', 'TRANSITIONS', 'TargetEstimate', 'TargetEstimator', 'TargetEstimatorConfig', 'TargetMotion', 'TargetRates', 'TargetState', 'TouchdownSummary', 'TransitionKind', 'TransitionRule', 'Tuning', 'UavMeasurement', 'VelocitySetpoint', 'WindProfile', 'XiPredictor', 'XiPredictorConfig', 'acceleration_ned', 'advance_target', 'approach_bearing', 'autopilot_reach', 'body_down_axis', 'body_down_axis_from_thrust', 'check_state', 'deck_frame', 'engagement_from_ned', 'evaluate_law', 'evaluate_law_batch', 'go_around_point', 'go_around_range', 'go_around_step', 'integrate_rates', 'k1_sufficient', 'k_equal_time', 'kinematics', 'matrices', 'non_finite_field', 'odd_power', 'polar_from_velocity_ned', 'range_time_lower_bound', 'reaching_gain', 'reaching_time', 'result_message', 'select_gains', 'sliding_variables', 'target_initial', 'target_rates', 'transition_rule', 'turning_frame_to_ned', 'validate_autopilot_config', 'validate_camera_config', 'validate_config', 'validate_final_approach_config', 'validate_finish_config', 'validate_gnss_error_config', 'validate_go_around_config', 'validate_landing_config', 'validate_landing_sim_config', 'validate_law_params', 'validate_rtk_baseline_config', 'validate_sim_config', 'validate_target_estimator_config', 'validate_target_motion', 'validate_xi_predictor_config', 'velocity_ned', 'wrap_angle']
class ParamType:
    """
    What a parameter holds.
    
    Members:
    
      Real : a double
    
      Integer : an int
    
      Boolean : a bool
    
      Choice : one of an enum's values (Param::choices)
    """
    Boolean: typing.ClassVar[ParamType]
    Choice: typing.ClassVar[ParamType]
    Integer: typing.ClassVar[ParamType]
    Real: typing.ClassVar[ParamType]
    __members__: typing.ClassVar[dict[str, ParamType]]
    @typing.overload
    def __eq__(self, other: ParamType) -> bool:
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
    def __ne__(self, other: ParamType) -> bool:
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
class ParamRange:
    """
    Where a parameter's value may lie.
    """
    @property
    def infinite_ok(self) -> bool:
        """
        +inf is allowed (none)
        """
    @property
    def max(self) -> float:
        ...
    @property
    def max_open(self) -> bool:
        ...
    @property
    def min(self) -> float:
        ...
    @property
    def min_open(self) -> bool:
        ...
    @property
    def text(self) -> str:
        """
        how it is written where its numbers would not say it, e.g. '(0, pi/2)'
        """
class ChoiceValue:
    """
    One value of a choice.
    """
    @property
    def doc(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Param:
    """
    One parameter of a config: declared once, in the core's table.
    """
    @property
    def choice_type(self) -> str:
        """
        a choice's enum, e.g. 'Scheme'
        """
    @property
    def choices(self) -> list[ChoiceValue]:
        ...
    @property
    def default(self) -> float:
        """
        its default (a choice's or a boolean's as its integer)
        """
    @property
    def default_text(self) -> str:
        """
        the default as the reference writes it
        """
    @property
    def doc(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def range(self) -> ParamRange:
        ...
    @property
    def range_text(self) -> str:
        """
        the range in words, e.g. 'positive and finite'
        """
    @property
    def type(self) -> ParamType:
        ...
    @property
    def unit(self) -> str:
        """
        '' for none
        """
class ParamTable:
    """
    A config's table: its parameters and sub-configs in declaration order.
    """
    def __repr__(self) -> str:
        ...
    @property
    def doc(self) -> str:
        ...
    @property
    def owned(self) -> list[str]:
        """
        its sub-configs' fields it sets itself (dotted): not its parameters
        """
    @property
    def params(self) -> list[Param]:
        ...
    @property
    def subs(self) -> list:
        """
        (name, table, doc) of each sub-config
        """
    @property
    def type_name(self) -> str:
        ...
class Result:
    """
    Result codes: 0 is success, negative values are errors.
    
    Members:
    
      Ok : command computed
    
      ErrorNonFiniteInput : a state field is NaN or infinite
    
      ErrorInvalidState : a state field is out of its domain (r_xy < 0, v_p < 0, v_t < 0 or |gamma| > pi/2)
    
      ErrorRangeTooSmall : r_xy is below guards.r_xy_min_m: psi_dot is undefined at the target
    
      ErrorSpeedTooSmall : v_p is below guards.v_p_min_mps: A is singular (det A = v_p^2 cos gamma)
    
      ErrorFlightPathVertical : cos(gamma) is below guards.cos_gamma_min: A is singular (det A = v_p^2 cos gamma)
    
      ErrorIllConditioned : the reciprocal condition number of A is below guards.rcond_min
    
      ErrorNonFiniteCommand : the solve overflowed: the inputs are too large for a finite command
    
      ErrorInvalidConfig : the config failed validation
    
      ErrorNoMeasurement : the target estimator has had no fix yet
    
      ErrorStaleEstimate : the newest fix is older than the estimator's max_prediction_s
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
        the offending field, dotted ('final_approach.shape')
        """
    @property
    def message(self) -> str:
        """
        why
        """
class Surface:
    """
    Which sliding surface is in force.
    
    Members:
    
      OnePhase : Eq. (Sdefn): S3 tracks psi - alpha_t -> zeta_des throughout
    
      Phase1 : Eq. (Sdefn2i): S3 tracks a fixed LOS azimuth psi -> xi
    
      Phase2 : Eq. (Sdefn2ii): as OnePhase, after the switch at R_switch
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
class CommandFlag:
    """
    Bits of Command.flags.
    
    Members:
    
      GuardSpeed : v_p < M1 and v_p_dot' < 0: v_p_dot set to 0
    
      GuardFlightPath : cos(gamma) < M2 and gamma_dot' gamma > 0: gamma_dot set to 0
    
      ClampVpDot : |v_p_dot| clamped to N1
    
      ClampAlphaPDot : |alpha_p_dot| clamped to N2
    
      ClampGammaDot : |gamma_dot| clamped to N3
    
      PhaseSwitched : Guidance: phase 1 -> 2 on this step
    
      StageSwitched : Guidance: a new multi-stage stage began on this step
    
      TurnAround : v_p <= M1, slowing, heading away from the LOS: alpha_p_dot = +-N2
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
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> EngagementState:
        ...
    def __deepcopy__(self, memo: dict) -> EngagementState:
        ...
    def __init__(self, *, r_xy: typing.SupportsFloat | typing.SupportsIndex = 0.0, r_z: typing.SupportsFloat | typing.SupportsIndex = 0.0, psi: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, gamma: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_t: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_ddot: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    def to_array(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The fields in STATE_FIELDS order.
        """
    @property
    def alpha_p(self) -> float:
        """
        UAV heading, bearing from North (rad; finite; default 0)
        """
    @alpha_p.setter
    def alpha_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_t(self) -> float:
        """
        target heading, bearing from North (rad; finite; default 0)
        """
    @alpha_t.setter
    def alpha_t(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_t_ddot(self) -> float:
        """
        target heading acceleration (rad/s^2; finite; default 0)
        """
    @alpha_t_ddot.setter
    def alpha_t_ddot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_t_dot(self) -> float:
        """
        target heading rate (rad/s; finite; default 0)
        """
    @alpha_t_dot.setter
    def alpha_t_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        UAV flight-path angle, positive climbing, in [-pi/2, pi/2] (rad; finite; default 0)
        """
    @gamma.setter
    def gamma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psi(self) -> float:
        """
        LOS azimuth UAV -> target, bearing from North (rad; finite; default 0)
        """
    @psi.setter
    def psi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_xy(self) -> float:
        """
        horizontal range UAV -> target (>= 0) (m; finite; default 0)
        """
    @r_xy.setter
    def r_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_z(self) -> float:
        """
        target height minus UAV height (negative when the UAV is above) (m; finite; default 0)
        """
    @r_z.setter
    def r_z(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p(self) -> float:
        """
        UAV speed (>= 0) (m/s; finite; default 0)
        """
    @v_p.setter
    def v_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_t(self) -> float:
        """
        target speed (>= 0) (m/s; finite; default 0)
        """
    @v_t.setter
    def v_t(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_t_dot(self) -> float:
        """
        target speed rate (m/s^2; finite; default 0)
        """
    @v_t_dot.setter
    def v_t_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Kinematics:
    """
    the engagement's kinematics
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> Kinematics:
        ...
    def __deepcopy__(self, memo: dict) -> Kinematics:
        ...
    def __init__(self, *, r_xy_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, r_z_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, psi_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, theta: typing.SupportsFloat | typing.SupportsIndex = 0.0, r: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def psi_dot(self) -> float:
        """
        Eq. (psidot) (rad/s)
        """
    @property
    def r(self) -> float:
        """
        range sqrt(r_xy^2 + r_z^2) (m)
        """
    @property
    def r_xy_dot(self) -> float:
        """
        Eq. (Rxydot) (m/s)
        """
    @property
    def r_z_dot(self) -> float:
        """
        Eq. (Rzdot) (m/s)
        """
    @property
    def theta(self) -> float:
        """
        LOS elevation atan2(-r_z, r_xy) (rad)
        """
class Gains:
    """
    the law's six gains (Tuning::Fixed)
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> Gains:
        ...
    def __deepcopy__(self, memo: dict) -> Gains:
        ...
    def __init__(self, *, k_a: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_b: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_c: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_1: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_2: typing.SupportsFloat | typing.SupportsIndex = 0.0, k_3: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def k_1(self) -> float:
        """
        reaching gain of S1 (Eq. Sdotdefn) (positive and finite; default 0)
        """
    @k_1.setter
    def k_1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_2(self) -> float:
        """
        reaching gain of S2 (Eq. Sdotdefn) (positive and finite; default 0)
        """
    @k_2.setter
    def k_2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_3(self) -> float:
        """
        reaching gain of S3 (Eq. Sdotdefn) (positive and finite; default 0)
        """
    @k_3.setter
    def k_3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_a(self) -> float:
        """
        decay rate of r_xy on the surface (Eq. Sdefn) (1/s; positive and finite; default 0)
        """
    @k_a.setter
    def k_a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_b(self) -> float:
        """
        decay rate of r_z + tan(theta_des) r_xy (Eq. Sdefn) (1/s; positive and finite; default 0)
        """
    @k_b.setter
    def k_b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_c(self) -> float:
        """
        decay rate of the azimuth error (Eq. Sdefn) (1/s; positive and finite; default 0)
        """
    @k_c.setter
    def k_c(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Limits:
    """
    Algorithm 1: the guards M1, M2 and the clamps N1..N3
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> Limits:
        ...
    def __deepcopy__(self, memo: dict) -> Limits:
        ...
    def __init__(self, *, v_p_dot_max: typing.SupportsFloat | typing.SupportsIndex = 10.0, alpha_p_dot_max: typing.SupportsFloat | typing.SupportsIndex = 1.5707963267948966, gamma_dot_max: typing.SupportsFloat | typing.SupportsIndex = 1.5707963267948966, v_p_min: typing.SupportsFloat | typing.SupportsIndex = 0.1, cos_gamma_min: typing.SupportsFloat | typing.SupportsIndex = 0.15, turn_around: bool = True) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def alpha_p_dot_max(self) -> float:
        """
        N2: |alpha_p_dot| clamped to this (rad/s; positive and finite; default 1.5708)
        """
    @alpha_p_dot_max.setter
    def alpha_p_dot_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cos_gamma_min(self) -> float:
        """
        M2: below it |gamma| is not commanded to grow (within (0, 1); default 0.15)
        """
    @cos_gamma_min.setter
    def cos_gamma_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma_dot_max(self) -> float:
        """
        N3: |gamma_dot| clamped to this (rad/s; positive and finite; default 1.5708)
        """
    @gamma_dot_max.setter
    def gamma_dot_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_around(self) -> bool:
        """
        slow, slowing and heading away from the LOS: turn toward it at N2 (default true)
        """
    @turn_around.setter
    def turn_around(self, arg0: bool) -> None:
        ...
    @property
    def v_p_dot_max(self) -> float:
        """
        N1: |v_p_dot| clamped to this (m/s^2; positive and finite; default 10)
        """
    @v_p_dot_max.setter
    def v_p_dot_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p_min(self) -> float:
        """
        M1: below it v_p is not commanded to fall further (m/s; positive and finite; default 0.1)
        """
    @v_p_min.setter
    def v_p_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SingularityGuards:
    """
    where the solve is refused rather than attempted
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> SingularityGuards:
        ...
    def __deepcopy__(self, memo: dict) -> SingularityGuards:
        ...
    def __init__(self, *, r_xy_min_m: typing.SupportsFloat | typing.SupportsIndex = 0.001, v_p_min_mps: typing.SupportsFloat | typing.SupportsIndex = 0.001, cos_gamma_min: typing.SupportsFloat | typing.SupportsIndex = 1e-06, rcond_min: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def cos_gamma_min(self) -> float:
        """
        refused below this cos(gamma) (within (0, 1); default 1e-06)
        """
    @cos_gamma_min.setter
    def cos_gamma_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_xy_min_m(self) -> float:
        """
        psi_dot = (...)/r_xy is refused below this range (m; positive and finite; default 0.001)
        """
    @r_xy_min_m.setter
    def r_xy_min_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rcond_min(self) -> float:
        """
        refused below this reciprocal 1-norm condition of A (within (0, 1); default 1e-12)
        """
    @rcond_min.setter
    def rcond_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p_min_mps(self) -> float:
        """
        det(A) = v_p^2 cos(gamma): refused below this speed (m/s; positive and finite; default 0.001)
        """
    @v_p_min_mps.setter
    def v_p_min_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LawParams:
    """
    everything one evaluation of the law needs
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> LawParams:
        ...
    def __deepcopy__(self, memo: dict) -> LawParams:
        ...
    def __init__(self, *, surface: Surface = Surface.OnePhase, theta_des: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, xi: typing.SupportsFloat | typing.SupportsIndex = 0.0, n: typing.SupportsInt | typing.SupportsIndex = 3, m: typing.SupportsInt | typing.SupportsIndex = 5, gains: Gains = ..., limits: Limits = ..., guards: SingularityGuards = ...) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def gains(self) -> Gains:
        """
        the gains in force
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
        reaching-law exponent denominator (odd, co-prime with n) (>= 1; default 5)
        """
    @m.setter
    def m(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def n(self) -> int:
        """
        reaching-law exponent numerator (odd, 0 < n < m) (>= 1; default 3)
        """
    @n.setter
    def n(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def surface(self) -> Surface:
        """
        sliding-variable form (default OnePhase)
        """
    @surface.setter
    def surface(self, arg0: Surface) -> None:
        ...
    @property
    def theta_des(self) -> float:
        """
        desired LOS elevation at touchdown (rad; within (0, pi/2) rad; default 0.785398)
        """
    @theta_des.setter
    def theta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def xi(self) -> float:
        """
        phase-1 LOS azimuth (rad; finite; default 0)
        """
    @xi.setter
    def xi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t at touchdown (rad; finite; default 0)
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
    factors of the automatic gain selection (Section III-D)
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> GainFactors:
        ...
    def __deepcopy__(self, memo: dict) -> GainFactors:
        ...
    def __init__(self, *, c: typing.SupportsFloat | typing.SupportsIndex = 1.5, kb_over_ka: typing.SupportsFloat | typing.SupportsIndex = 3.0, kc_over_ka: typing.SupportsFloat | typing.SupportsIndex = 2.0, k1_margin: typing.SupportsFloat | typing.SupportsIndex = 1.0, k_min: typing.SupportsFloat | typing.SupportsIndex = 0.01) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def c(self) -> float:
        """
        k_a = c / max(r_xy0, r_xy_floor_m) (paper: 1.5) (m/s; positive and finite; default 1.5)
        """
    @c.setter
    def c(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k1_margin(self) -> float:
        """
        k_1 = k1_margin x the sufficient value (positive and finite; default 1)
        """
    @k1_margin.setter
    def k1_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_min(self) -> float:
        """
        floor of k_1, k_2, k_3 (keeps a correcting gain when S_i0 = 0) (positive and finite; default 0.01)
        """
    @k_min.setter
    def k_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kb_over_ka(self) -> float:
        """
        k_b = kb_over_ka k_a (paper: 3; Section III-D: k_b > k_a) (finite and > 1; default 3)
        """
    @kb_over_ka.setter
    def kb_over_ka(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kc_over_ka(self) -> float:
        """
        k_c = kc_over_ka k_a (paper: 2; Section III-D: k_c > k_a) (finite and > 1; default 2)
        """
    @kc_over_ka.setter
    def kc_over_ka(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Scheme:
    """
    One-phase (Section III) or two-phase (Section V) guidance.
    
    Members:
    
      OnePhase : Eq. (Sdefn) throughout
    
      TwoPhase : Eq. (Sdefn2i) while r_xy > r_switch_m, then Eq. (Sdefn2ii)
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
    
      Fixed : the given gains (phase 2: gains_phase2): the paper's Tables 1 and 2
    
      MultiStage : re-tuned at each stage by Section III-D (Section VI), with a re-tuning floor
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
class MultiStageRule:
    """
    Section VI's multi-stage re-tuning, and the finish's floor and final stage
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> MultiStageRule:
        ...
    def __deepcopy__(self, memo: dict) -> MultiStageRule:
        ...
    def __init__(self, *, stage_shrink_ratio: typing.SupportsFloat | typing.SupportsIndex = 0.5, stage_regrow_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, r_xy_floor_m: typing.SupportsFloat | typing.SupportsIndex = 3.0, final_kb_over_ka: typing.SupportsFloat | typing.SupportsIndex = 6.0, final_kc_over_ka: typing.SupportsFloat | typing.SupportsIndex = 8.0, factors: GainFactors = ...) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def factors(self) -> GainFactors:
        """
        selection factors of every stage but the final one
        """
    @factors.setter
    def factors(self, arg0: GainFactors) -> None:
        ...
    @property
    def final_kb_over_ka(self) -> float:
        """
        k_b / k_a of the final stage (finite and > 1; default 6)
        """
    @final_kb_over_ka.setter
    def final_kb_over_ka(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_kc_over_ka(self) -> float:
        """
        k_c / k_a of the final stage (finite and > 1; default 8)
        """
    @final_kc_over_ka.setter
    def final_kc_over_ka(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_xy_floor_m(self) -> float:
        """
        no ordinary re-tuning below this range; 0 gives the rule as printed (m; finite and >= 0 m; default 3)
        """
    @r_xy_floor_m.setter
    def r_xy_floor_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stage_regrow_m(self) -> float:
        """
        new stage when r_xy >= r_xy at the stage's start + this (paper: 5) (m; positive and finite; default 5)
        """
    @stage_regrow_m.setter
    def stage_regrow_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stage_shrink_ratio(self) -> float:
        """
        new stage when r_xy <= ratio x r_xy at the stage's start (paper: halved) (within (0, 1); default 0.5)
        """
    @stage_shrink_ratio.setter
    def stage_shrink_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GuidanceConfig:
    """
    the paper's guidance: surfaces, gains, Algorithm 1
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> GuidanceConfig:
        ...
    def __deepcopy__(self, memo: dict) -> GuidanceConfig:
        ...
    def __init__(self, *, scheme: Scheme = Scheme.TwoPhase, tuning: Tuning = Tuning.MultiStage, theta_des: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, xi: typing.SupportsFloat | typing.SupportsIndex = 0.0, r_switch_m: typing.SupportsFloat | typing.SupportsIndex = 7.5, n: typing.SupportsInt | typing.SupportsIndex = 3, m: typing.SupportsInt | typing.SupportsIndex = 5, gains: Gains = ..., gains_phase2: Gains = ..., multistage: MultiStageRule = ..., limits: Limits = ..., guards: SingularityGuards = ...) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def gains(self) -> Gains:
        """
        Tuning::Fixed: the one-phase or phase-1 gains
        """
    @gains.setter
    def gains(self, arg0: Gains) -> None:
        ...
    @property
    def gains_phase2(self) -> Gains:
        """
        Tuning::Fixed with Scheme::TwoPhase: the phase-2 gains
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
        reaching-law exponent denominator (paper: 5; odd, co-prime with n) (>= 1; default 5)
        """
    @m.setter
    def m(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def multistage(self) -> MultiStageRule:
        """
        Tuning::MultiStage
        """
    @multistage.setter
    def multistage(self, arg0: MultiStageRule) -> None:
        ...
    @property
    def n(self) -> int:
        """
        reaching-law exponent numerator (paper: 3; odd, 0 < n < m) (>= 1; default 3)
        """
    @n.setter
    def n(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def r_switch_m(self) -> float:
        """
        the phase switch range R_switch (paper: 7.5) (m; positive and finite; default 7.5)
        """
    @r_switch_m.setter
    def r_switch_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def scheme(self) -> Scheme:
        """
        one- or two-phase surfaces (default TwoPhase)
        """
    @scheme.setter
    def scheme(self, arg0: Scheme) -> None:
        ...
    @property
    def theta_des(self) -> float:
        """
        desired LOS elevation at touchdown (rad; within (0, pi/2) rad; default 0.785398)
        """
    @theta_des.setter
    def theta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tuning(self) -> Tuning:
        """
        fixed or automatic gains (default MultiStage)
        """
    @tuning.setter
    def tuning(self, arg0: Tuning) -> None:
        ...
    @property
    def xi(self) -> float:
        """
        phase-1 LOS azimuth (paper: 0) (rad; finite; default 0)
        """
    @xi.setter
    def xi(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t at touchdown (0: from behind the vehicle) (rad; finite; default 0)
        """
    @zeta_des.setter
    def zeta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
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
class VelocitySetpoint:
    """
    the velocity setpoint the rates integrate into
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> VelocitySetpoint:
        ...
    def __deepcopy__(self, memo: dict) -> VelocitySetpoint:
        ...
    def __init__(self, *, v_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_p: typing.SupportsFloat | typing.SupportsIndex = 0.0, gamma: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def alpha_p(self) -> float:
        """
        heading, bearing from North, in (-pi, pi] (rad; finite; default 0)
        """
    @alpha_p.setter
    def alpha_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        flight-path angle, positive climbing (rad; finite; default 0)
        """
    @gamma.setter
    def gamma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p(self) -> float:
        """
        speed (>= 0) (m/s; finite; default 0)
        """
    @v_p.setter
    def v_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MotionKind:
    """
    The ground vehicle's motion model.
    
    Members:
    
      Stationary : never moves
    
      Straight : constant speed and heading
    
      ConstantTurn : constant speed, alpha_t_dot = turn_rate_rads (a circle)
    
      SinusoidalTurn : constant speed, alpha_t_dot = amplitude_rads sin(omega_rads t)
    
      ConstantAcceleration : constant heading, v_t_dot = accel_mps2 (speed kept within [0, speed_max_mps])
    
      Schedule : piecewise-constant speed rate and turn rate, segment after segment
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
    one piece of a schedule
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> MotionSegment:
        ...
    def __deepcopy__(self, memo: dict) -> MotionSegment:
        ...
    def __init__(self, *, duration_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, accel_mps2: typing.SupportsFloat | typing.SupportsIndex = 0.0, turn_rate_rads: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def accel_mps2(self) -> float:
        """
        speed rate (m/s^2; finite; default 0)
        """
    @accel_mps2.setter
    def accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def duration_s(self) -> float:
        """
        how long the segment lasts (s; positive and finite; default 0)
        """
    @duration_s.setter
    def duration_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_rate_rads(self) -> float:
        """
        heading rate (rad/s; finite; default 0)
        """
    @turn_rate_rads.setter
    def turn_rate_rads(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TargetMotion:
    """
    the ground vehicle's motion model
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> TargetMotion:
        ...
    def __deepcopy__(self, memo: dict) -> TargetMotion:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Keyword arguments set any field; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def accel_mps2(self) -> float:
        """
        ConstantAcceleration: the speed rate (m/s^2; finite; default 0)
        """
    @accel_mps2.setter
    def accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def amplitude_rads(self) -> float:
        """
        SinusoidalTurn: the heading rate's amplitude A (rad/s; finite; default 0)
        """
    @amplitude_rads.setter
    def amplitude_rads(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_rad(self) -> float:
        """
        initial heading, bearing from North (rad; finite; default 0)
        """
    @heading_rad.setter
    def heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kind(self) -> MotionKind:
        """
        the model (default Stationary)
        """
    @kind.setter
    def kind(self, arg0: MotionKind) -> None:
        ...
    @property
    def omega_rads(self) -> float:
        """
        SinusoidalTurn: its angular frequency w (rad/s; finite; default 0)
        """
    @omega_rads.setter
    def omega_rads(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def segments(self) -> list[MotionSegment]:
        """
        Schedule: the segments, in order (at most 32)
        """
    @segments.setter
    def segments(self, arg1: collections.abc.Sequence[MotionSegment]) -> None:
        ...
    @property
    def speed_max_mps(self) -> float:
        """
        ConstantAcceleration and Schedule: the speed ceiling (m/s; > 0 m/s (inf: none); default 1e+09)
        """
    @speed_max_mps.setter
    def speed_max_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        initial speed (Stationary: ignored, 0) (m/s; finite and >= 0 m/s; default 0)
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_rate_rads(self) -> float:
        """
        ConstantTurn: the heading rate (rad/s; finite; default 0)
        """
    @turn_rate_rads.setter
    def turn_rate_rads(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TargetRates:
    """
    the vehicle's rates the law reads
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> TargetRates:
        ...
    def __deepcopy__(self, memo: dict) -> TargetRates:
        ...
    def __init__(self, *, v_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_ddot: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def alpha_t_ddot(self) -> float:
        """
        heading acceleration (a schedule's jumps are not impulses: 0) (rad/s^2; finite; default 0)
        """
    @alpha_t_ddot.setter
    def alpha_t_ddot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def alpha_t_dot(self) -> float:
        """
        heading rate (rad/s; finite; default 0)
        """
    @alpha_t_dot.setter
    def alpha_t_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_t_dot(self) -> float:
        """
        speed rate (m/s^2; finite; default 0)
        """
    @v_t_dot.setter
    def v_t_dot(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TargetState:
    """
    the vehicle's horizontal state
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> TargetState:
        ...
    def __deepcopy__(self, memo: dict) -> TargetState:
        ...
    def __init__(self, *, north_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, east_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, heading_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def east_m(self) -> float:
        """
        position East (m; finite; default 0)
        """
    @east_m.setter
    def east_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_rad(self) -> float:
        """
        heading, bearing from North (not wrapped: integrates continuously) (rad; finite; default 0)
        """
    @heading_rad.setter
    def heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def north_m(self) -> float:
        """
        position North (m; finite; default 0)
        """
    @north_m.setter
    def north_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        speed (m/s; finite; default 0)
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StopReason:
    """
    Why a simulation stopped.
    
    Members:
    
      Running : not stopped
    
      Touchdown : r_xy < touchdown_r_xy_m and |r_z| < touchdown_r_z_m
    
      TimeLimit : t reached t_max_s
    
      GuidanceError : the guidance returned an error status (Summary::guidance_status says which)
    
      BelowDeck : the UAV went more than touchdown_r_z_m below the deck away from it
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
class InitialConditions:
    """
    the engagement's start
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> InitialConditions:
        ...
    def __deepcopy__(self, memo: dict) -> InitialConditions:
        ...
    def __init__(self, *, r_xy0_m: typing.SupportsFloat | typing.SupportsIndex = 100.0, r_z0_m: typing.SupportsFloat | typing.SupportsIndex = -173.20508075688772, psi0_rad: typing.SupportsFloat | typing.SupportsIndex = -1.0471975511965976, v_p0_mps: typing.SupportsFloat | typing.SupportsIndex = 5.0, alpha_p0_rad: typing.SupportsFloat | typing.SupportsIndex = -1.0471975511965976, gamma0_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def alpha_p0_rad(self) -> float:
        """
        initial UAV heading (rad; finite; default -1.0472)
        """
    @alpha_p0_rad.setter
    def alpha_p0_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma0_rad(self) -> float:
        """
        initial UAV flight-path angle (rad; within (-pi/2, pi/2) rad; default 0)
        """
    @gamma0_rad.setter
    def gamma0_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psi0_rad(self) -> float:
        """
        initial LOS azimuth (rad; finite; default -1.0472)
        """
    @psi0_rad.setter
    def psi0_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_xy0_m(self) -> float:
        """
        initial horizontal range (m; finite and >= 0 m; default 100)
        """
    @r_xy0_m.setter
    def r_xy0_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_z0_m(self) -> float:
        """
        initial vehicle height minus UAV height (m; finite; default -173.205)
        """
    @r_z0_m.setter
    def r_z0_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_p0_mps(self) -> float:
        """
        initial UAV speed (m/s; finite and >= 0 m/s; default 5)
        """
    @v_p0_mps.setter
    def v_p0_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SimConfig:
    """
    the paper's point-mass engagement
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> SimConfig:
        ...
    def __deepcopy__(self, memo: dict) -> SimConfig:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Keyword arguments set any field; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def control_period_s(self) -> float:
        """
        the guidance period (s; within [0.0001, 1] s; default 0.0166667)
        """
    @control_period_s.setter
    def control_period_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def guidance(self) -> GuidanceConfig:
        """
        the guidance under test
        """
    @guidance.setter
    def guidance(self, arg0: GuidanceConfig) -> None:
        ...
    @property
    def initial(self) -> InitialConditions:
        """
        the engagement's start
        """
    @initial.setter
    def initial(self, arg0: InitialConditions) -> None:
        ...
    @property
    def record(self) -> bool:
        """
        keep a Sample per control period (the run's choice)
        """
    @record.setter
    def record(self, arg0: bool) -> None:
        ...
    @property
    def substeps(self) -> int:
        """
        RK4 steps per control period (within [1, 1000]; default 1)
        """
    @substeps.setter
    def substeps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_max_s(self) -> float:
        """
        the time limit (s; within (0, 100000] s; default 300)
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
        touchdown when r_xy is below this ... (m; positive and finite; default 0.3)
        """
    @touchdown_r_xy_m.setter
    def touchdown_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_z_m(self) -> float:
        """
        ... and |r_z| below this (m; positive and finite; default 0.3)
        """
    @touchdown_r_z_m.setter
    def touchdown_r_z_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
class TargetEstimatorConfig:
    """
    the vehicle's EKF: its process noise, measurement model and gate
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> TargetEstimatorConfig:
        ...
    def __deepcopy__(self, memo: dict) -> TargetEstimatorConfig:
        ...
    def __init__(self, *, latency_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, accel_noise: typing.SupportsFloat | typing.SupportsIndex = 0.5, turn_snap_noise: typing.SupportsFloat | typing.SupportsIndex = 1.0, pos_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.1, vel_sigma_mps: typing.SupportsFloat | typing.SupportsIndex = 0.1, heading_sigma_rad: typing.SupportsFloat | typing.SupportsIndex = 0.02, gate_pos_m: typing.SupportsFloat | typing.SupportsIndex = 3.0, gate_vel_mps: typing.SupportsFloat | typing.SupportsIndex = 3.0, gate_heading_rad: typing.SupportsFloat | typing.SupportsIndex = 0.8, reset_after_s: typing.SupportsFloat | typing.SupportsIndex = 2.0, max_prediction_s: typing.SupportsFloat | typing.SupportsIndex = 10.0, bias_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, bias_tau_s: typing.SupportsFloat | typing.SupportsIndex = 60.0, drift_sigma_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, drift_tau_s: typing.SupportsFloat | typing.SupportsIndex = 5.0, relative_pos_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.05, reorder_window_s: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def accel_noise(self) -> float:
        """
        spectral density of w_a (a' = w_a) (m/s^3/sqrt(Hz); within [0, 1e+06] m/s^3/sqrt(Hz); default 0.5)
        """
    @accel_noise.setter
    def accel_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bias_sigma_m(self) -> float:
        """
        beta's steady 1-sigma per axis: the deck receiver's error less the UAV's (0: none modelled; ~2 m for two uncorrected GNSS receivers) (m; within [0, 1000] m; default 0)
        """
    @bias_sigma_m.setter
    def bias_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bias_tau_s(self) -> float:
        """
        beta's time constant (the receivers' errors wander) (s; within [1, 100000] s; default 60)
        """
    @bias_tau_s.setter
    def bias_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drift_sigma_mps(self) -> float:
        """
        u's steady 1-sigma per axis: the rate of the UAV's receiver error, its frame's drift (0: none modelled) (m/s; within [0, 1000] m/s; default 0)
        """
    @drift_sigma_mps.setter
    def drift_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drift_tau_s(self) -> float:
        """
        u's time constant (s; within [0.1, 100000] s; default 5)
        """
    @drift_tau_s.setter
    def drift_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_heading_rad(self) -> float:
        """
        a heading residual within this is never gated (rad; finite and >= 0 rad; default 0.8)
        """
    @gate_heading_rad.setter
    def gate_heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_pos_m(self) -> float:
        """
        a position residual within this is never gated (m; finite and >= 0 m; default 3)
        """
    @gate_pos_m.setter
    def gate_pos_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_vel_mps(self) -> float:
        """
        a velocity residual within this is never gated (m/s; finite and >= 0 m/s; default 3)
        """
    @gate_vel_mps.setter
    def gate_vel_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_sigma_rad(self) -> float:
        """
        a heading fix's 1-sigma noise (floored at 1e-4 rad) (rad; within [0, 1e+06] rad; default 0.02)
        """
    @heading_sigma_rad.setter
    def heading_sigma_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_s(self) -> float:
        """
        a fix's age at reception when it gives none (s; finite and >= 0 s; default 0)
        """
    @latency_s.setter
    def latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_prediction_s(self) -> float:
        """
        the longest the model predicts across: a later fix restarts, at() refuses (s; within (0, 60] s; default 10)
        """
    @max_prediction_s.setter
    def max_prediction_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pos_sigma_m(self) -> float:
        """
        a position fix's 1-sigma noise (floored at 1 mm) (m; within [0, 1e+06] m; default 0.1)
        """
    @pos_sigma_m.setter
    def pos_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relative_pos_sigma_m(self) -> float:
        """
        a relative fix's 1-sigma noise when it gives none (floored at 1 mm) (m; within [0, 1e+06] m; default 0.05)
        """
    @relative_pos_sigma_m.setter
    def relative_pos_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reorder_window_s(self) -> float:
        """
        a fix taken up to this long before the newest is fused in its place, the later ones replayed (at most TargetEstimator::kReplayFixes of them); older: OutOfOrder (0: every older fix) (s; within [0, 10] s; default 0.5)
        """
    @reorder_window_s.setter
    def reorder_window_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reset_after_s(self) -> float:
        """
        fixes gated this long restart the filter from the newest (s; finite and >= 0 s; default 2)
        """
    @reset_after_s.setter
    def reset_after_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_snap_noise(self) -> float:
        """
        spectral density of w_w (omega_ddot' = w_w); lower (0.3) for a noisy heading (rad/s^4/sqrt(Hz); within [0, 1e+06] rad/s^4/sqrt(Hz); default 1)
        """
    @turn_snap_noise.setter
    def turn_snap_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def vel_sigma_mps(self) -> float:
        """
        a velocity fix's 1-sigma noise (floored at 1 mm/s) (m/s; within [0, 1e+06] m/s; default 0.1)
        """
    @vel_sigma_mps.setter
    def vel_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FixVerdict:
    """
    What the target estimator did with a fix (negative: not used).
    
    Members:
    
      Used : predicted to its time and updated
    
      Started : the first fix: the filter starts from it
    
      Restarted : gated for reset_after_s, or after a gap past max_prediction_s: starts again from it
    
      Gated : its innovation failed the gate: a glitch, not flown
    
      NonFinite : a field it gives is NaN or infinite
    
      OutOfOrder : taken before a fix already used, beyond reorder_window_s or kReplayFixes
    
      InvalidConfig : the estimator's config is invalid
    
      PositionOutOfRange : north_m or east_m beyond TargetEstimator::kMaxFixPosition_m (1e7 m)
    
      VelocityOutOfRange : vel_north_mps or vel_east_mps beyond TargetEstimator::kMaxFixSpeed_mps (1e3 m/s)
    
      HeadingOutOfRange : heading_rad beyond TargetEstimator::kMaxFixHeading_rad (1e6 rad) either way
    
      SigmaOutOfRange : pos_sigma_m negative or beyond TargetEstimator::kMaxFixSigma_m (1e6 m)
    """
    Gated: typing.ClassVar[FixVerdict]
    HeadingOutOfRange: typing.ClassVar[FixVerdict]
    InvalidConfig: typing.ClassVar[FixVerdict]
    NonFinite: typing.ClassVar[FixVerdict]
    OutOfOrder: typing.ClassVar[FixVerdict]
    PositionOutOfRange: typing.ClassVar[FixVerdict]
    Restarted: typing.ClassVar[FixVerdict]
    SigmaOutOfRange: typing.ClassVar[FixVerdict]
    Started: typing.ClassVar[FixVerdict]
    Used: typing.ClassVar[FixVerdict]
    VelocityOutOfRange: typing.ClassVar[FixVerdict]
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
    the vehicle's state at one time
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> TargetEstimate:
        ...
    def __deepcopy__(self, memo: dict) -> TargetEstimate:
        ...
    def __init__(self, *, t_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, north_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, east_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_t: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t: typing.SupportsFloat | typing.SupportsIndex = 0.0, v_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_dot: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_t_ddot: typing.SupportsFloat | typing.SupportsIndex = 0.0, age_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, bias_north_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, bias_east_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, drift_north_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, drift_east_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, relative_age_s: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def age_s(self) -> float:
        """
        time since the newest fix used was taken (s)
        """
    @property
    def alpha_t(self) -> float:
        """
        heading of the motion, [-pi, pi] (rad)
        """
    @property
    def alpha_t_ddot(self) -> float:
        """
        heading acceleration (rad/s^2)
        """
    @property
    def alpha_t_dot(self) -> float:
        """
        heading rate (rad/s)
        """
    @property
    def bias_east_m(self) -> float:
        """
        beta East (m)
        """
    @property
    def bias_north_m(self) -> float:
        """
        beta North: the deck's absolute fixes less its position (m)
        """
    @property
    def drift_east_mps(self) -> float:
        """
        u East (m/s)
        """
    @property
    def drift_north_mps(self) -> float:
        """
        u North: the UAV's frame's drift (m/s)
        """
    @property
    def east_m(self) -> float:
        """
        position East (m)
        """
    @property
    def north_m(self) -> float:
        """
        position North (m)
        """
    @property
    def relative_age_s(self) -> float:
        """
        time since the newest relative fix used was taken (inf: none) (s)
        """
    @property
    def t_s(self) -> float:
        """
        the time it is predicted to (s)
        """
    @property
    def v_t(self) -> float:
        """
        speed along the direction of motion, >= 0 (m/s)
        """
    @property
    def v_t_dot(self) -> float:
        """
        speed rate (m/s^2)
        """
class TargetEstimator:
    """
    The ground vehicle's EKF (constant acceleration, constant turn jerk): fixes in, the law's target variables out, predicted to the guidance's time.
    """
    MAX_FIX_HEADING_RAD: typing.ClassVar[float] = 1000000.0
    MAX_FIX_POSITION_M: typing.ClassVar[float] = 10000000.0
    MAX_FIX_SIGMA_M: typing.ClassVar[float] = 1000000.0
    MAX_FIX_SPEED_MPS: typing.ClassVar[float] = 1000.0
    REPLAY_FIXES: typing.ClassVar[int] = 16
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
    def update(self, received_s: typing.SupportsFloat | typing.SupportsIndex, north_m: typing.SupportsFloat | typing.SupportsIndex, east_m: typing.SupportsFloat | typing.SupportsIndex, vel_ne_mps: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(2)"] | None = None, heading_rad: typing.SupportsFloat | typing.SupportsIndex | None = None, age_s: typing.SupportsFloat | typing.SupportsIndex | None = None, relative: bool = False, pos_sigma_m: typing.SupportsFloat | typing.SupportsIndex | None = None) -> FixVerdict:
        """
        One fix, received at received_s and taken age_s earlier (default: config.latency_s). relative: a relative fix (the vector UAV->deck added to the UAV's measured position when it was taken); pos_sigma_m: its own 1-sigma position noise. The verdict's .used says whether it was used; a bad fix is refused, never raised: NonFinite, OutOfOrder, Gated, or PositionOutOfRange, VelocityOutOfRange, HeadingOutOfRange, SigmaOutOfRange past MAX_FIX_POSITION_M, MAX_FIX_SPEED_MPS, MAX_FIX_HEADING_RAD, MAX_FIX_SIGMA_M.
        """
    @property
    def config(self) -> TargetEstimatorConfig:
        """
        the config
        """
    @property
    def covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[12, 12]"]:
        """
        its covariance, a copy
        """
    @property
    def divergence_restarts(self) -> int:
        """
        restarts after the state or covariance went non-finite or left the state's envelope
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
    def last_relative_s(self) -> float:
        """
        when the newest relative fix used was taken, s (-inf before one)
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
    def relative_used(self) -> int:
        """
        relative fixes used
        """
    @property
    def reordered(self) -> int:
        """
        fixes fused out of the order received, in their place (a replay each)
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
    def state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[12, 1]"]:
        """
        the state (n, e, v, alpha, omega, a, omega_dot, omega_ddot, beta_n, beta_e, u_n, u_e) at t_s, a copy
        """
    @property
    def t_s(self) -> float:
        """
        the time the state is at, s (-inf before a fix)
        """
class FinalApproachConfig:
    """
    the final approach: the line to the deck, its speed, loops and hold
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> FinalApproachConfig:
        ...
    def __deepcopy__(self, memo: dict) -> FinalApproachConfig:
        ...
    def __init__(self, *, theta_des: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, touchdown_r_xy_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, touchdown_r_z_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.2, shape: typing.SupportsFloat | typing.SupportsIndex = 3.0, track_ki: typing.SupportsFloat | typing.SupportsIndex = 0.6, track_int_max_m: typing.SupportsFloat | typing.SupportsIndex = 0.75, track_kd: typing.SupportsFloat | typing.SupportsIndex = 0.5, lead_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, lead_fade_rads2: typing.SupportsFloat | typing.SupportsIndex = 0.17453292519943295, hold_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, hold_min_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, hold_err_m: typing.SupportsFloat | typing.SupportsIndex = 0.025, hold_ease_s: typing.SupportsFloat | typing.SupportsIndex = 0.5, hold_max_s: typing.SupportsFloat | typing.SupportsIndex = 8.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def hold_ease_s(self) -> float:
        """
        the closing eased out and in over this (s; finite and >= 0.001 s; default 0.5)
        """
    @hold_ease_s.setter
    def hold_ease_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_err_m(self) -> float:
        """
        hold while the UAV is more than this across the line (m; finite and >= 0.001 m; default 0.025)
        """
    @hold_err_m.setter
    def hold_err_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_m(self) -> float:
        """
        the hold's window begins this far before the box (0: off) (m; finite and >= 0 m; default 0)
        """
    @hold_m.setter
    def hold_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_max_s(self) -> float:
        """
        holding this long in all at most (s; finite and >= 0 s; default 8)
        """
    @hold_max_s.setter
    def hold_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_min_m(self) -> float:
        """
        ... and ends this far before it (m; finite and >= 0 m; default 0.3)
        """
    @hold_min_m.setter
    def hold_min_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lead_fade_rads2(self) -> float:
        """
        the lead fades out as |alpha_t_ddot| grows to this (rad/s^2; positive and finite; default 0.174533)
        """
    @lead_fade_rads2.setter
    def lead_fade_rads2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lead_s(self) -> float:
        """
        the feed-forward led by this (0: none) (s; within [0, 1] s; default 0)
        """
    @lead_s.setter
    def lead_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def shape(self) -> float:
        """
        the offset from the line shrinks as (distance past the box)^shape (finite and >= 1; default 3)
        """
    @shape.setter
    def shape(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        the closing speed at the box (m/s; positive and finite; default 0.2)
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_des(self) -> float:
        """
        desired LOS elevation at touchdown (in a LandingConfig: the guidance's) (rad; within (0, pi/2) rad; default 0.785398)
        """
    @theta_des.setter
    def theta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_xy_m(self) -> float:
        """
        the touchdown box: r_xy below this ... (m; positive and finite; default 0.3)
        """
    @touchdown_r_xy_m.setter
    def touchdown_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_z_m(self) -> float:
        """
        ... and |r_z| below this (m; positive and finite; default 0.3)
        """
    @touchdown_r_z_m.setter
    def touchdown_r_z_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_int_max_m(self) -> float:
        """
        the integral held within this (m; positive and finite; default 0.75)
        """
    @track_int_max_m.setter
    def track_int_max_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_kd(self) -> float:
        """
        damping: kd (line's velocity - UAV's) added to the velocity sent (1/s; finite and >= 0 1/s; default 0.5)
        """
    @track_kd.setter
    def track_kd(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def track_ki(self) -> float:
        """
        the outer integral loop's gain (0: off) (1/s; finite and >= 0 1/s; default 0.6)
        """
    @track_ki.setter
    def track_ki(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t at touchdown (in a LandingConfig: the guidance's) (rad; finite; default 0)
        """
    @zeta_des.setter
    def zeta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HoldEvent:
    """
    What the final approach's hold gate did in a cycle.
    
    Members:
    
      Unchanged : nothing changed
    
      Holding : the UAV went more than hold_err_m across the line in the window: holding
    
      OnLineAgain : back within two thirds of hold_err_m: closing again
    
      HeldTooLong : held hold_max_s in all: closing again, for good
    
      InsideHoldMin : eased past hold_min_m while held: closing again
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
class FinishConfig:
    """
    the finish: the descent onto the deck and contact
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> FinishConfig:
        ...
    def __deepcopy__(self, memo: dict) -> FinishConfig:
        ...
    def __init__(self, *, descent_mps: typing.SupportsFloat | typing.SupportsIndex = 0.3, contact_height_m: typing.SupportsFloat | typing.SupportsIndex = 0.05, contact_vertical_mps: typing.SupportsFloat | typing.SupportsIndex = 0.2) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def contact_height_m(self) -> float:
        """
        contact: the UAV this close above the deck ... (m; positive and finite; default 0.05)
        """
    @contact_height_m.setter
    def contact_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def contact_vertical_mps(self) -> float:
        """
        ... and slower than this vertically (m/s; positive and finite; default 0.2)
        """
    @contact_vertical_mps.setter
    def contact_vertical_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def descent_mps(self) -> float:
        """
        descent rate relative to the deck (m/s; positive and finite; default 0.3)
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
    the go-around: its retry point and the flight to it
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> GoAroundConfig:
        ...
    def __deepcopy__(self, memo: dict) -> GoAroundConfig:
        ...
    def __init__(self, *, theta_des: typing.SupportsFloat | typing.SupportsIndex = 0.7853981633974483, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, back_m: typing.SupportsFloat | typing.SupportsIndex = 6.0, climb_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, speed_mps: typing.SupportsFloat | typing.SupportsIndex = 3.0, reach_share: typing.SupportsFloat | typing.SupportsIndex = 0.25, min_back_m: typing.SupportsFloat | typing.SupportsIndex = 2.5) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def back_m(self) -> float:
        """
        the retry point's horizontal range from the deck (m; positive and finite; default 6)
        """
    @back_m.setter
    def back_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def climb_m(self) -> float:
        """
        its least height above the deck (m; positive and finite; default 5)
        """
    @climb_m.setter
    def climb_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_back_m(self) -> float:
        """
        the point no nearer than this (at most back_m) (m; positive and finite; default 2.5)
        """
    @min_back_m.setter
    def min_back_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_share(self) -> float:
        """
        the share of the autopilot's reach the ride may ask (within (0, 1]; default 0.25)
        """
    @reach_share.setter
    def reach_share(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_mps(self) -> float:
        """
        the horizontal speed relative to the deck at most (m/s; positive and finite; default 3)
        """
    @speed_mps.setter
    def speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_des(self) -> float:
        """
        desired LOS elevation (in a LandingConfig: the guidance's) (rad; within (0, pi/2) rad; default 0.785398)
        """
    @theta_des.setter
    def theta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t (in a LandingConfig: the guidance's) (rad; finite; default 0)
        """
    @zeta_des.setter
    def zeta_des(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class XiPredictorConfig:
    """
    phase 1's xi: the touchdown's bearing predicted to the phase switch
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> XiPredictorConfig:
        ...
    def __deepcopy__(self, memo: dict) -> XiPredictorConfig:
        ...
    def __init__(self, *, zeta_des: typing.SupportsFloat | typing.SupportsIndex = 0.0, r_switch_m: typing.SupportsFloat | typing.SupportsIndex = 7.5, window_s: typing.SupportsFloat | typing.SupportsIndex = 8.0, min_closing_mps: typing.SupportsFloat | typing.SupportsIndex = 1.0, tau_s: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def min_closing_mps(self) -> float:
        """
        the closing speed below which t_go stops growing (m/s; positive and finite; default 1)
        """
    @min_closing_mps.setter
    def min_closing_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_switch_m(self) -> float:
        """
        the phase switch range (in a LandingConfig: the guidance's) (m; positive and finite; default 7.5)
        """
    @r_switch_m.setter
    def r_switch_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tau_s(self) -> float:
        """
        xi's smoothing time constant (s; positive and finite; default 1)
        """
    @tau_s.setter
    def tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def window_s(self) -> float:
        """
        the headings the line is fitted to (s; within (0, 100] s; default 8)
        """
    @window_s.setter
    def window_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def zeta_des(self) -> float:
        """
        desired psi - alpha_t at touchdown (in a LandingConfig: the guidance's) (rad; finite; default 0)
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
class TransitionKind:
    """
    What a transition is: on toward the deck, a go-around, an abort, ...
    
    Members:
    
      None_ : no transition
    
      Landing : on toward the deck
    
      GoAround : a go-around: the approach is flown again
    
      Retry : the retry after a go-around
    
      Hold : holding while the vehicle's data is away
    
      Resume : a new engagement after a hold or the caller's outage
    
      Abort : the landing is given up
    """
    Abort: typing.ClassVar[TransitionKind]
    GoAround: typing.ClassVar[TransitionKind]
    Hold: typing.ClassVar[TransitionKind]
    Landing: typing.ClassVar[TransitionKind]
    None_: typing.ClassVar[TransitionKind]
    Resume: typing.ClassVar[TransitionKind]
    Retry: typing.ClassVar[TransitionKind]
    __members__: typing.ClassVar[dict[str, TransitionKind]]
    @typing.overload
    def __eq__(self, other: TransitionKind) -> bool:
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
    def __ne__(self, other: TransitionKind) -> bool:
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
    
      None_ : no transition yet
    
      Engaged : engage(): the guidance begins
    
      FinalApproachRange : r_xy below final_approach_m, near the line
    
      TouchdownBox : the touchdown box met slowly enough
    
      Contact : on the deck
    
      AnglesOffAt1m : approach angles more than go_around_angle_rad off at r_xy = 1 m
    
      TooFastAtBox : relative speed at the box above max_touchdown_speed_mps
    
      RangeGrewAfterSwitch : r_xy past phase2_max_r_xy_m after the phase switch
    
      LowAndWide : below go_around_height_m while wide of the deck
    
      LostLine : the final approach more than final_lost_m from its point
    
      FinishTimeout : no contact within finish_timeout_s
    
      Retry : the retry point reached: the final approach down the line from it
    
      RetriesUsedUp : a go-around with no retry left, climbed to go_around.climb_m
    
      GoAroundTimeout : the retry point not reached within go_around_timeout_s
    
      TargetStale : no fix for stale_target_s
    
      TargetBack : fixes again after a hold
    
      TargetTimeout : no fix for stale_target_s + target_timeout_s
    
      Resumed : resume() after the caller's outage (its link)
    
      SetpointRefused : the law refused, or its setpoint was out of the envelope, for refuse_timeout_s
    
      RangeGrowth : the range grew range_growth_m past its least in the approach
    
      ReseedStorm : reseed_storm re-seeds within reseed_storm_s
    
      EstimateFailed : the estimator could not give the vehicle's state
    
      RetryByGuidance : the retry point reached: the guidance again (retry_on_line off, or the point off the line)
    
      PositionJump : the UAV's measured position jumped position_jump_m from where its last one put it (a GPS glitch, an EKF reset)
    
      RelativeFixLost : no relative fix for relative_timeout_s in the final approach or finish, farther than relative_blind_m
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
    PositionJump: typing.ClassVar[LandingReason]
    RangeGrewAfterSwitch: typing.ClassVar[LandingReason]
    RangeGrowth: typing.ClassVar[LandingReason]
    RelativeFixLost: typing.ClassVar[LandingReason]
    ReseedStorm: typing.ClassVar[LandingReason]
    Resumed: typing.ClassVar[LandingReason]
    RetriesUsedUp: typing.ClassVar[LandingReason]
    Retry: typing.ClassVar[LandingReason]
    RetryByGuidance: typing.ClassVar[LandingReason]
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
class TransitionRule:
    """
    One row of the transition table: a reason, its state and kind.
    """
    def __repr__(self) -> str:
        ...
    @property
    def doc(self) -> str:
        ...
    @property
    def kind(self) -> TransitionKind:
        ...
    @property
    def reason(self) -> LandingReason:
        ...
    @property
    def state(self) -> LandingState:
        """
        the state it leads to
        """
class SetpointKind:
    """
    What the caller sends this cycle.
    
    Members:
    
      None_ : nothing (Idle, Done, Aborted)
    
      Velocity : vel_ned + acc_ned (SET_POSITION_TARGET_LOCAL_NED, position ignored)
    
      PositionVelocity : pos_ned + vel_ned + acc_ned
    
      Brake : hold pos_ned: velocity and acceleration zero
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
    
      None_ : not refused
    
      Law : the guidance refused the state (command.status)
    
      NonFinite : a non-finite setpoint
    
      HorizontalSpeed : faster than max_speed_mps horizontally
    
      VerticalSpeed : faster than max_vertical_mps vertically
    
      Acceleration : more than max_accel_mps2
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
    
      Reseeded : the reference was more than reseed_m from the UAV: re-seeded
    
      FinalHold : the final approach's hold gate changed (LandingOutput::line.hold)
    
      Refused : a setpoint was refused this cycle (refusal says why): braking
    
      At1m : r_xy fell below 1 m: the approach angles were judged (summary().at_1m_*)
    
      LawStepped : the guidance ran this cycle (command, law_state valid)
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
    the whole landing
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> LandingConfig:
        ...
    def __deepcopy__(self, memo: dict) -> LandingConfig:
        ...
    def __init__(self, *, control_period_s: typing.SupportsFloat | typing.SupportsIndex = 0.016666666666666666, xi_follows_target: bool = True, law_position_reference: bool = False, send_position: bool = False, uav_lead: bool = True, engage_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 1.0, reseed_m: typing.SupportsFloat | typing.SupportsIndex = 2.0, reach_xy_mps2: typing.SupportsFloat | typing.SupportsIndex = ..., reach_z_mps2: typing.SupportsFloat | typing.SupportsIndex = ..., drag_ff_per_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, final_approach_m: typing.SupportsFloat | typing.SupportsIndex = 4.0, final_track_kp: typing.SupportsFloat | typing.SupportsIndex = 1.0, final_lost_m: typing.SupportsFloat | typing.SupportsIndex = 1.5, touchdown_r_xy_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, touchdown_r_z_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, max_touchdown_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 0.5, finish_timeout_s: typing.SupportsFloat | typing.SupportsIndex = 10.0, go_around_angle_rad: typing.SupportsFloat | typing.SupportsIndex = 0.3490658503988659, go_around_height_m: typing.SupportsFloat | typing.SupportsIndex = 1.0, go_around_r_xy_m: typing.SupportsFloat | typing.SupportsIndex = 1.5, go_around_timeout_s: typing.SupportsFloat | typing.SupportsIndex = 30.0, retries: typing.SupportsInt | typing.SupportsIndex = 1, retry_on_line: bool = True, retry_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 1.0, phase2_max_r_xy_m: typing.SupportsFloat | typing.SupportsIndex = 20.0, stale_target_s: typing.SupportsFloat | typing.SupportsIndex = 1.0, target_timeout_s: typing.SupportsFloat | typing.SupportsIndex = 5.0, refuse_timeout_s: typing.SupportsFloat | typing.SupportsIndex = 1.0, reseed_storm: typing.SupportsInt | typing.SupportsIndex = 0, reseed_storm_s: typing.SupportsFloat | typing.SupportsIndex = 2.0, range_growth_m: typing.SupportsFloat | typing.SupportsIndex = 25.0, relative_timeout_s: typing.SupportsFloat | typing.SupportsIndex = 1.0, relative_blind_m: typing.SupportsFloat | typing.SupportsIndex = 1.0, position_jump_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, max_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 15.0, max_vertical_mps: typing.SupportsFloat | typing.SupportsIndex = 5.0, max_accel_mps2: typing.SupportsFloat | typing.SupportsIndex = 20.0, guidance: GuidanceConfig = ..., estimator: TargetEstimatorConfig = ..., final_approach: FinalApproachConfig = ..., finish: FinishConfig = ..., go_around: GoAroundConfig = ..., xi: XiPredictorConfig = ...) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def control_period_s(self) -> float:
        """
        the rate integration's step: the caller's cycle (the bridge and LandingSim set it from their rate) (s; within (0, 1] s; default 0.0166667)
        """
    @control_period_s.setter
    def control_period_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drag_ff_per_s(self) -> float:
        """
        a linear drag added to every setpoint's acceleration, for an autopilot that adds it as thrust (not ArduCopter) (1/s; finite and >= 0 1/s; default 0)
        """
    @drag_ff_per_s.setter
    def drag_ff_per_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def engage_speed_mps(self) -> float:
        """
        the reference's least speed at a seed (m/s; positive and finite; default 1)
        """
    @engage_speed_mps.setter
    def engage_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def estimator(self) -> TargetEstimatorConfig:
        """
        the vehicle's EKF
        """
    @estimator.setter
    def estimator(self, arg0: TargetEstimatorConfig) -> None:
        ...
    @property
    def final_approach(self) -> FinalApproachConfig:
        """
        the line to the deck
        """
    @final_approach.setter
    def final_approach(self, arg0: FinalApproachConfig) -> None:
        ...
    @property
    def final_approach_m(self) -> float:
        """
        the final approach below this r_xy (0: none) (m; finite and >= 0 m; default 4)
        """
    @final_approach_m.setter
    def final_approach_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_lost_m(self) -> float:
        """
        the final approach lost past this from its point (m; positive and finite; default 1.5)
        """
    @final_lost_m.setter
    def final_lost_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_track_kp(self) -> float:
        """
        Velocity setpoints' pull toward the line's point (1/s; finite and >= 0 1/s; default 1)
        """
    @final_track_kp.setter
    def final_track_kp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def finish(self) -> FinishConfig:
        """
        the descent onto the deck
        """
    @finish.setter
    def finish(self, arg0: FinishConfig) -> None:
        ...
    @property
    def finish_timeout_s(self) -> float:
        """
        no contact within this of the box: go around (s; positive and finite; default 10)
        """
    @finish_timeout_s.setter
    def finish_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around(self) -> GoAroundConfig:
        """
        the go-around's retry point
        """
    @go_around.setter
    def go_around(self, arg0: GoAroundConfig) -> None:
        ...
    @property
    def go_around_angle_rad(self) -> float:
        """
        approach angle errors at r_xy = 1 m above this: go around (rad; within (0, pi) rad; default 0.349066)
        """
    @go_around_angle_rad.setter
    def go_around_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_height_m(self) -> float:
        """
        lower than this above the deck ... (m; positive and finite; default 1)
        """
    @go_around_height_m.setter
    def go_around_height_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_r_xy_m(self) -> float:
        """
        ... while farther than this (x max(1, 1/tan(theta_des))): go around (m; positive and finite; default 1.5)
        """
    @go_around_r_xy_m.setter
    def go_around_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def go_around_timeout_s(self) -> float:
        """
        the retry point within this (s; positive and finite; default 30)
        """
    @go_around_timeout_s.setter
    def go_around_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def guidance(self) -> GuidanceConfig:
        """
        the paper's guidance, flown in the approach
        """
    @guidance.setter
    def guidance(self, arg0: GuidanceConfig) -> None:
        ...
    @property
    def law_position_reference(self) -> bool:
        """
        the law's UAV position: the reference's (else the measured) (default false)
        """
    @law_position_reference.setter
    def law_position_reference(self, arg0: bool) -> None:
        ...
    @property
    def max_accel_mps2(self) -> float:
        """
        ... acceleration (m/s^2; positive and finite; default 20)
        """
    @max_accel_mps2.setter
    def max_accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed_mps(self) -> float:
        """
        the envelope of what is sent: horizontal speed (m/s; positive and finite; default 15)
        """
    @max_speed_mps.setter
    def max_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_touchdown_speed_mps(self) -> float:
        """
        relative speed at the box above this: go around (m/s; positive and finite; default 0.5)
        """
    @max_touchdown_speed_mps.setter
    def max_touchdown_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_vertical_mps(self) -> float:
        """
        ... vertical speed (m/s; positive and finite; default 5)
        """
    @max_vertical_mps.setter
    def max_vertical_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phase2_max_r_xy_m(self) -> float:
        """
        r_xy past this after the phase switch: go around (m; positive and finite; default 20)
        """
    @phase2_max_r_xy_m.setter
    def phase2_max_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_jump_m(self) -> float:
        """
        the UAV's measured position this far from where its last one and its velocity put it: abort (m; positive and finite; default 5)
        """
    @position_jump_m.setter
    def position_jump_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_growth_m(self) -> float:
        """
        the range grown this far past its least in the approach: abort (m; positive and finite; default 25)
        """
    @range_growth_m.setter
    def range_growth_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_xy_mps2(self) -> float:
        """
        the law's horizontal acceleration within this (inf: none; set_reach, autopilot_reach) (m/s^2; > 0 m/s^2 (inf: none); default inf)
        """
    @reach_xy_mps2.setter
    def reach_xy_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_z_mps2(self) -> float:
        """
        ... and its vertical (inf: none) (m/s^2; > 0 m/s^2 (inf: none); default inf)
        """
    @reach_z_mps2.setter
    def reach_z_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def refuse_timeout_s(self) -> float:
        """
        refused setpoints for this long: abort (s; positive and finite; default 1)
        """
    @refuse_timeout_s.setter
    def refuse_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relative_blind_m(self) -> float:
        """
        within this of the deck (3-D) a lost relative fix is flown on: the estimated bias corrects the absolute fixes (m; finite and >= 0 m; default 1)
        """
    @relative_blind_m.setter
    def relative_blind_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relative_timeout_s(self) -> float:
        """
        once a relative fix was used: none for this long in FinalApproach or Finish, beyond relative_blind_m: go around (0: off) (s; finite and >= 0 s; default 1)
        """
    @relative_timeout_s.setter
    def relative_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reseed_m(self) -> float:
        """
        re-seed when the reference is this far from the UAV (m; positive and finite; default 2)
        """
    @reseed_m.setter
    def reseed_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reseed_storm(self) -> int:
        """
        this many re-seeds within reseed_storm_s: abort (0: off) (within [0, 64]; default 0)
        """
    @reseed_storm.setter
    def reseed_storm(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reseed_storm_s(self) -> float:
        """
        the re-seed storm's window (s; positive and finite; default 2)
        """
    @reseed_storm_s.setter
    def reseed_storm_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def retries(self) -> int:
        """
        go-arounds that retry (within [0, 100]; default 1)
        """
    @retries.setter
    def retries(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def retry_on_line(self) -> bool:
        """
        a retry flies the final approach down the line from the retry point (else the guidance again) (default true)
        """
    @retry_on_line.setter
    def retry_on_line(self, arg0: bool) -> None:
        ...
    @property
    def retry_speed_mps(self) -> float:
        """
        the retry's closing speed where it begins (m/s; positive and finite; default 1)
        """
    @retry_speed_mps.setter
    def retry_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def send_position(self) -> bool:
        """
        PositionVelocity setpoints throughout (else Velocity) (default false)
        """
    @send_position.setter
    def send_position(self, arg0: bool) -> None:
        ...
    @property
    def stale_target_s(self) -> float:
        """
        no fix for this long: hold (s; positive and finite; default 1)
        """
    @stale_target_s.setter
    def stale_target_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_timeout_s(self) -> float:
        """
        ... and abort when it goes on this long (s; positive and finite; default 5)
        """
    @target_timeout_s.setter
    def target_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_xy_m(self) -> float:
        """
        the touchdown box: r_xy below this ... (m; positive and finite; default 0.3)
        """
    @touchdown_r_xy_m.setter
    def touchdown_r_xy_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touchdown_r_z_m(self) -> float:
        """
        ... and |r_z| below this (m; positive and finite; default 0.3)
        """
    @touchdown_r_z_m.setter
    def touchdown_r_z_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_lead(self) -> bool:
        """
        the UAV's measurement brought to the cycle's time (+ vel x age) (default true)
        """
    @uav_lead.setter
    def uav_lead(self, arg0: bool) -> None:
        ...
    @property
    def xi(self) -> XiPredictorConfig:
        """
        phase 1's xi
        """
    @xi.setter
    def xi(self, arg0: XiPredictorConfig) -> None:
        ...
    @property
    def xi_follows_target(self) -> bool:
        """
        phase 1's xi from the XiPredictor (else the guidance's fixed xi) (default true)
        """
    @xi_follows_target.setter
    def xi_follows_target(self, arg0: bool) -> None:
        ...
class Reach:
    """
    The accelerations the law is held within, m/s^2 (inf: none).
    """
    def __repr__(self) -> str:
        ...
    @property
    def xy_mps2(self) -> float:
        ...
    @property
    def z_mps2(self) -> float:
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
    def add_fix(self, received_s: typing.SupportsFloat | typing.SupportsIndex, north_m: typing.SupportsFloat | typing.SupportsIndex, east_m: typing.SupportsFloat | typing.SupportsIndex, vel_ne_mps: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(2)"] | None = None, heading_rad: typing.SupportsFloat | typing.SupportsIndex | None = None, age_s: typing.SupportsFloat | typing.SupportsIndex | None = None, relative: bool = False, pos_sigma_m: typing.SupportsFloat | typing.SupportsIndex | None = None) -> FixVerdict:
        """
        One vehicle fix, as TargetEstimator.update; returns its FixVerdict.
        """
    def engage(self, uav: UavMeasurement) -> None:
        """
        Starts the landing where the UAV is. ValueError naming the field (t_s, pos_ned, vel_ned, age_s) of a non-finite measurement; RuntimeError without an estimate of the vehicle.
        """
    def resume(self, uav: UavMeasurement) -> None:
        """
        A new engagement after the caller's outage: Approach, reason Resumed. ValueError naming the field of a non-finite measurement (nothing changed); RuntimeError before engage or without an estimate.
        """
    def set_reach(self, reach_xy_mps2: typing.SupportsFloat | typing.SupportsIndex, reach_z_mps2: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        The autopilot's acceleration limits for the law.
        """
    def step(self, uav: UavMeasurement) -> LandingOutput:
        """
        One cycle: the setpoint to send and the state. ValueError naming the field (t_s, pos_ned, vel_ned, age_s) of a non-finite measurement (nothing changed); RuntimeError before engage.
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
class GnssErrorConfig:
    """
    a GNSS receiver's position error: a Gauss-Markov bias and white noise
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> GnssErrorConfig:
        ...
    def __deepcopy__(self, memo: dict) -> GnssErrorConfig:
        ...
    def __init__(self, *, bias_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, bias_tau_s: typing.SupportsFloat | typing.SupportsIndex = 60.0, bias_sigma_d_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, white_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, white_sigma_d_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, smoothing_tau_s: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def bias_sigma_d_m(self) -> float:
        """
        the bias's steady 1-sigma, Down (0: none) (m; within [0, 1000] m; default 0)
        """
    @bias_sigma_d_m.setter
    def bias_sigma_d_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bias_sigma_m(self) -> float:
        """
        the bias's steady 1-sigma, North and East each (0: none) (m; within [0, 1000] m; default 0)
        """
    @bias_sigma_m.setter
    def bias_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bias_tau_s(self) -> float:
        """
        its time constant (first-order Gauss-Markov) (s; within (0, 1e+06] s; default 60)
        """
    @bias_tau_s.setter
    def bias_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def smoothing_tau_s(self) -> float:
        """
        the bias as a filter reports it (an autopilot's EKF): low-passed with this time constant (0: raw) (s; within [0, 10000] s; default 0)
        """
    @smoothing_tau_s.setter
    def smoothing_tau_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def white_sigma_d_m(self) -> float:
        """
        ... Down (m; within [0, 1000] m; default 0)
        """
    @white_sigma_d_m.setter
    def white_sigma_d_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def white_sigma_m(self) -> float:
        """
        white noise on each fix, 1-sigma, North and East each (m; within [0, 1000] m; default 0)
        """
    @white_sigma_m.setter
    def white_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CameraConfig:
    """
    a downward camera's fix of the deck: rate, latency, view, ranges, noise
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> CameraConfig:
        ...
    def __deepcopy__(self, memo: dict) -> CameraConfig:
        ...
    def __init__(self, *, rate_hz: typing.SupportsFloat | typing.SupportsIndex = 25.0, latency_s: typing.SupportsFloat | typing.SupportsIndex = 0.075, fov_half_angle_rad: typing.SupportsFloat | typing.SupportsIndex = 1.0471975511965976, stabilised: bool = False, min_range_m: typing.SupportsFloat | typing.SupportsIndex = 1.0, max_range_m: typing.SupportsFloat | typing.SupportsIndex = 30.0, noise_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.01, noise_per_m: typing.SupportsFloat | typing.SupportsIndex = 0.005, dropout: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def dropout(self) -> float:
        """
        the probability a frame with the marker in view gives no fix (within [0, 1]; default 0)
        """
    @dropout.setter
    def dropout(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fov_half_angle_rad(self) -> float:
        """
        the view: a cone about the camera's axis of this half-angle (60 deg: a 120 deg lens) (rad; within (0, pi/2) rad; default 1.0472)
        """
    @fov_half_angle_rad.setter
    def fov_half_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_s(self) -> float:
        """
        from a frame to its measurement's reception (s; within [0, 2] s; default 0.075)
        """
    @latency_s.setter
    def latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_range_m(self) -> float:
        """
        no fix farther than this (the marker too small) (m; positive and finite; default 30)
        """
    @max_range_m.setter
    def max_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_range_m(self) -> float:
        """
        no fix nearer than this (the marker fills the view) (m; finite and >= 0 m; default 1)
        """
    @min_range_m.setter
    def min_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_per_m(self) -> float:
        """
        ... growing by this per metre of range (m/m; within [0, 1] m/m; default 0.005)
        """
    @noise_per_m.setter
    def noise_per_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_sigma_m(self) -> float:
        """
        1-sigma noise per axis at zero range (m; within [0, 100] m; default 0.01)
        """
    @noise_sigma_m.setter
    def noise_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_hz(self) -> float:
        """
        frames per second (Hz; within [0.1, 1000] Hz; default 25)
        """
    @rate_hz.setter
    def rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stabilised(self) -> bool:
        """
        the axis held straight down (a gimbal); else the UAV's body down axis (default false)
        """
    @stabilised.setter
    def stabilised(self, arg0: bool) -> None:
        ...
class RtkBaselineConfig:
    """
    an RTK moving-baseline vector: rate, latency, noise, fix losses
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> RtkBaselineConfig:
        ...
    def __deepcopy__(self, memo: dict) -> RtkBaselineConfig:
        ...
    def __init__(self, *, rate_hz: typing.SupportsFloat | typing.SupportsIndex = 5.0, latency_s: typing.SupportsFloat | typing.SupportsIndex = 0.1, sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.02, sigma_d_m: typing.SupportsFloat | typing.SupportsIndex = 0.04, max_baseline_m: typing.SupportsFloat | typing.SupportsIndex = 1000.0, loss_rate_per_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, loss_mean_s: typing.SupportsFloat | typing.SupportsIndex = 2.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def latency_s(self) -> float:
        """
        from a vector's epoch to its reception (s; within [0, 2] s; default 0.1)
        """
    @latency_s.setter
    def latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def loss_mean_s(self) -> float:
        """
        a loss's mean duration (exponential) (s; within (0, 10000] s; default 2)
        """
    @loss_mean_s.setter
    def loss_mean_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def loss_rate_per_s(self) -> float:
        """
        fix losses begin at this rate (0: none) (1/s; within [0, 100] 1/s; default 0)
        """
    @loss_rate_per_s.setter
    def loss_rate_per_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_baseline_m(self) -> float:
        """
        no fix on a longer baseline (m; positive and finite; default 1000)
        """
    @max_baseline_m.setter
    def max_baseline_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_hz(self) -> float:
        """
        vectors per second (Hz; within [0.1, 100] Hz; default 5)
        """
    @rate_hz.setter
    def rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_d_m(self) -> float:
        """
        ... Down (m; within [0, 100] m; default 0.04)
        """
    @sigma_d_m.setter
    def sigma_d_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma_m(self) -> float:
        """
        1-sigma noise, North and East each (m; within [0, 100] m; default 0.02)
        """
    @sigma_m.setter
    def sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SensorStatus:
    """
    What a relative sensor's sample() came to.
    
    Members:
    
      Measured : a measurement (the output is set)
    
      NotDue : no frame or epoch is due yet (before next_sample_s())
    
      OutOfView : the deck is outside the camera's cone
    
      TooNear : nearer than min_range_m
    
      TooFar : farther than max_range_m (the camera's) or max_baseline_m (the RTK's)
    
      Dropout : the frame gave no fix (dropout)
    
      FixLost : the RTK's fix is lost
    
      NonFiniteInput : t_s, the vector or the axis is NaN or infinite (or the axis zero)
    
      InvalidConfig : the sensor's config is invalid
    """
    Dropout: typing.ClassVar[SensorStatus]
    FixLost: typing.ClassVar[SensorStatus]
    InvalidConfig: typing.ClassVar[SensorStatus]
    Measured: typing.ClassVar[SensorStatus]
    NonFiniteInput: typing.ClassVar[SensorStatus]
    NotDue: typing.ClassVar[SensorStatus]
    OutOfView: typing.ClassVar[SensorStatus]
    TooFar: typing.ClassVar[SensorStatus]
    TooNear: typing.ClassVar[SensorStatus]
    __members__: typing.ClassVar[dict[str, SensorStatus]]
    @typing.overload
    def __eq__(self, other: SensorStatus) -> bool:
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
    def __ne__(self, other: SensorStatus) -> bool:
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
class RelativeMeasurement:
    """
    A relative sensor's measurement of the vector from the UAV to the deck.
    """
    def __repr__(self) -> str:
        ...
    @property
    def age_s(self) -> float:
        """
        its age at reception (the sensor's latency), s
        """
    @property
    def received_s(self) -> float:
        """
        taken_s + latency_s: deliver it then, s
        """
    @property
    def rel_ned_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        measured UAV -> deck, NED, m
        """
    @property
    def sigma_d_m(self) -> float:
        """
        ... Down, m
        """
    @property
    def sigma_m(self) -> float:
        """
        its 1-sigma noise, North and East each, m
        """
    @property
    def taken_s(self) -> float:
        """
        the frame's or epoch's time, s
        """
class GnssError:
    """
    A GNSS receiver's position error: a first-order Gauss-Markov bias and white noise.
    """
    def __init__(self, config: GnssErrorConfig = ..., seed: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        Raises ConfigError (with .field) on a bad config.
        """
    def reset(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Start again from seed.
        """
    def sample(self, t_s: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        The error (NED, m) of a fix taken at t_s: the bias advanced to t_s exactly, plus white noise. A t_s before the last leaves the bias where it is. ValueError for a non-finite t_s.
        """
    @property
    def bias_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the bias at the last sample as the fixes carry it (smoothed; NED, m)
        """
    @property
    def config(self) -> GnssErrorConfig:
        """
        the config
        """
    @property
    def raw_bias_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the Gauss-Markov bias before the smoothing (NED, m)
        """
    @property
    def t_s(self) -> float:
        """
        the last sample's time, s (-inf before one)
        """
class Camera:
    """
    A downward camera's fix of the deck: rate, latency, a cone of view about its axis, ranges, noise growing with range.
    """
    def __init__(self, config: CameraConfig = ..., seed: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        Raises ConfigError (with .field) on a bad config.
        """
    def reset(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Start again from seed.
        """
    def sample(self, t_s: typing.SupportsFloat | typing.SupportsIndex, rel_ned_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], body_down_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None = None) -> typing.Any:
        """
        A frame at t_s when one is due, of the true vector UAV -> deck (NED, m), the UAV's body down axis body_down_ned (None: level). The RelativeMeasurement, or None (last_status says why). ValueError for a non-finite input.
        """
    def sigma_at(self, range_m: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        the per-axis 1-sigma at a range, m
        """
    @property
    def config(self) -> CameraConfig:
        """
        the config
        """
    @property
    def last_status(self) -> SensorStatus:
        """
        the last sample()'s SensorStatus
        """
    @property
    def next_sample_s(self) -> float:
        """
        when the next frame is due, s
        """
class RtkBaseline:
    """
    An RTK moving-baseline vector UAV -> deck: rate, latency, cm noise, fix losses.
    """
    def __init__(self, config: RtkBaselineConfig = ..., seed: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        Raises ConfigError (with .field) on a bad config.
        """
    def reset(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Start again from seed.
        """
    def sample(self, t_s: typing.SupportsFloat | typing.SupportsIndex, rel_ned_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Any:
        """
        An epoch at t_s when one is due, of the true vector UAV -> deck (NED, m): the RelativeMeasurement, or None (last_status says why). ValueError for a non-finite input.
        """
    @property
    def config(self) -> RtkBaselineConfig:
        """
        the config
        """
    @property
    def last_status(self) -> SensorStatus:
        """
        the last sample()'s SensorStatus
        """
    @property
    def lost(self) -> bool:
        """
        the fix is lost now
        """
    @property
    def lost_until_s(self) -> float:
        """
        ... until then, s
        """
    @property
    def next_sample_s(self) -> float:
        """
        when the next epoch is due, s
        """
class WindProfile:
    """
    SIM_WIND_T: how SITL's mean wind varies with height.
    
    Members:
    
      SquareLaw : below SIM_WIND_T_ALT: x sqrt(h / SIM_WIND_T_ALT) (SITL's default)
    
      NoProfile : the same at every height
    
      Linear : + (h - SIM_WIND_T_ALT) x SIM_WIND_T_COEF, at least 0
    """
    Linear: typing.ClassVar[WindProfile]
    NoProfile: typing.ClassVar[WindProfile]
    SquareLaw: typing.ClassVar[WindProfile]
    __members__: typing.ClassVar[dict[str, WindProfile]]
    @typing.overload
    def __eq__(self, other: WindProfile) -> bool:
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
    def __ne__(self, other: WindProfile) -> bool:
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
class AutopilotConfig:
    """
    ArduCopter's GUIDED in the air and SITL's airframe, as the simulator's autopilot model
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> AutopilotConfig:
        ...
    def __deepcopy__(self, memo: dict) -> AutopilotConfig:
        ...
    def __init__(self, *, guid_timeout_s: typing.SupportsFloat | typing.SupportsIndex = 3.0, guid_no_position_xy: bool = False, guid_no_velocity_xy: bool = False, wp_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 10.0, wp_speed_up_mps: typing.SupportsFloat | typing.SupportsIndex = 2.5, wp_speed_dn_mps: typing.SupportsFloat | typing.SupportsIndex = 1.5, wp_accel_mps2: typing.SupportsFloat | typing.SupportsIndex = 2.5, wp_accel_z_mps2: typing.SupportsFloat | typing.SupportsIndex = 1.0, psc_pos_xy_p: typing.SupportsFloat | typing.SupportsIndex = 1.0, psc_vel_xy_p: typing.SupportsFloat | typing.SupportsIndex = 2.0, psc_vel_xy_i: typing.SupportsFloat | typing.SupportsIndex = 1.0, psc_vel_xy_d: typing.SupportsFloat | typing.SupportsIndex = 0.25, psc_vel_xy_imax_mps2: typing.SupportsFloat | typing.SupportsIndex = 10.0, psc_vel_xy_filt_hz: typing.SupportsFloat | typing.SupportsIndex = 5.0, psc_pos_z_p: typing.SupportsFloat | typing.SupportsIndex = 1.0, psc_vel_z_p: typing.SupportsFloat | typing.SupportsIndex = 5.0, psc_vel_z_filt_hz: typing.SupportsFloat | typing.SupportsIndex = 5.0, psc_acc_z_p: typing.SupportsFloat | typing.SupportsIndex = 0.05, psc_acc_z_i: typing.SupportsFloat | typing.SupportsIndex = 0.1, psc_acc_z_imax: typing.SupportsFloat | typing.SupportsIndex = 0.8, psc_acc_z_filt_hz: typing.SupportsFloat | typing.SupportsIndex = 20.0, psc_jerk_xy_mps3: typing.SupportsFloat | typing.SupportsIndex = 5.0, psc_jerk_z_mps3: typing.SupportsFloat | typing.SupportsIndex = 5.0, angle_max_rad: typing.SupportsFloat | typing.SupportsIndex = 0.5235987755982988, atc_input_tc_s: typing.SupportsFloat | typing.SupportsIndex = 0.15, atc_accel_max_radss: typing.SupportsFloat | typing.SupportsIndex = 19.198621771937624, mot_thst_hover: typing.SupportsFloat | typing.SupportsIndex = 0.39, mot_thst_expo: typing.SupportsFloat | typing.SupportsIndex = 0.65, sim_att_tc_s: typing.SupportsFloat | typing.SupportsIndex = 0.02, sim_thr_tc_s: typing.SupportsFloat | typing.SupportsIndex = 0.05, sim_drag_mcoef_per_s: typing.SupportsFloat | typing.SupportsIndex = 0.25, sim_drag_bcoef_kgm2: typing.SupportsFloat | typing.SupportsIndex = 17.2, air_density_kgm3: typing.SupportsFloat | typing.SupportsIndex = 1.225, sim_wind_spd_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, sim_wind_dir_rad: typing.SupportsFloat | typing.SupportsIndex = 3.141592653589793, sim_wind_dir_z_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, sim_wind_turb_mps: typing.SupportsFloat | typing.SupportsIndex = 0.0, sim_wind_t: WindProfile = WindProfile.SquareLaw, sim_wind_t_alt_m: typing.SupportsFloat | typing.SupportsIndex = 60.0, sim_wind_t_coef: typing.SupportsFloat | typing.SupportsIndex = 0.01, sim_rate_hz: typing.SupportsFloat | typing.SupportsIndex = 1200.0) -> None:
        """
        Keyword arguments set fields; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
    @property
    def air_density_kgm3(self) -> float:
        """
        rho of the body drag (kg/m^3; finite and >= 0 kg/m^3; default 1.225)
        """
    @air_density_kgm3.setter
    def air_density_kgm3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angle_max_rad(self) -> float:
        """
        ANGLE_MAX [ATC_ANGLE_MAX]: the lean-angle limit (rad; within (0, 80 deg) rad; default 0.523599)
        """
    @angle_max_rad.setter
    def angle_max_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def atc_accel_max_radss(self) -> float:
        """
        ATC_ACCEL_R_MAX (110000 cdeg/s^2) (rad/s^2; positive and finite; default 19.1986)
        """
    @atc_accel_max_radss.setter
    def atc_accel_max_radss(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def atc_input_tc_s(self) -> float:
        """
        ATC_INPUT_TC: the attitude command model's time constant (s; finite and >= 0 s; default 0.15)
        """
    @atc_input_tc_s.setter
    def atc_input_tc_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def guid_no_position_xy(self) -> bool:
        """
        GUID_OPTIONS bit 4: no horizontal position correction of velocities (default false)
        """
    @guid_no_position_xy.setter
    def guid_no_position_xy(self, arg0: bool) -> None:
        ...
    @property
    def guid_no_velocity_xy(self) -> bool:
        """
        GUID_OPTIONS bit 5: no horizontal velocity correction either (default false)
        """
    @guid_no_velocity_xy.setter
    def guid_no_velocity_xy(self, arg0: bool) -> None:
        ...
    @property
    def guid_timeout_s(self) -> float:
        """
        GUID_TIMEOUT: a setpoint older than this is stopped (at least 0.1 s) (s; positive and finite; default 3)
        """
    @guid_timeout_s.setter
    def guid_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mot_thst_expo(self) -> float:
        """
        MOT_THST_EXPO: the thrust curve (1 - e) t + e t^2 (within [-1, 1]; default 0.65)
        """
    @mot_thst_expo.setter
    def mot_thst_expo(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mot_thst_hover(self) -> float:
        """
        MOT_THST_HOVER: SITL's copter's hover throttle (within (0, 1); default 0.39)
        """
    @mot_thst_hover.setter
    def mot_thst_hover(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_acc_z_filt_hz(self) -> float:
        """
        its error filter (Hz; positive and finite; default 20)
        """
    @psc_acc_z_filt_hz.setter
    def psc_acc_z_filt_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_acc_z_i(self) -> float:
        """
        PSC_ACCZ_I x 0.1 [PSC_D_ACC_I]: throttle per m/s^2 s (1/(m/s); finite and >= 0 1/(m/s); default 0.1)
        """
    @psc_acc_z_i.setter
    def psc_acc_z_i(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_acc_z_imax(self) -> float:
        """
        its I term's limit (at least the hover throttle), throttle (finite and >= 0; default 0.8)
        """
    @psc_acc_z_imax.setter
    def psc_acc_z_imax(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_acc_z_p(self) -> float:
        """
        PSC_ACCZ_P x 0.1 [PSC_D_ACC_P]: throttle per m/s^2 (1/(m/s^2); finite and >= 0 1/(m/s^2); default 0.05)
        """
    @psc_acc_z_p.setter
    def psc_acc_z_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_jerk_xy_mps3(self) -> float:
        """
        PSC_JERK_XY [PSC_JERK_NE] (m/s^3; positive and finite; default 5)
        """
    @psc_jerk_xy_mps3.setter
    def psc_jerk_xy_mps3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_jerk_z_mps3(self) -> float:
        """
        PSC_JERK_Z [PSC_JERK_D] (m/s^3; positive and finite; default 5)
        """
    @psc_jerk_z_mps3.setter
    def psc_jerk_z_mps3(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_pos_xy_p(self) -> float:
        """
        PSC_POSXY_P [PSC_NE_POS_P] (1/s; positive and finite; default 1)
        """
    @psc_pos_xy_p.setter
    def psc_pos_xy_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_pos_z_p(self) -> float:
        """
        PSC_POSZ_P [PSC_D_POS_P] (1/s; positive and finite; default 1)
        """
    @psc_pos_z_p.setter
    def psc_pos_z_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_d(self) -> float:
        """
        PSC_VELXY_D [PSC_NE_VEL_D] (finite and >= 0; default 0.25)
        """
    @psc_vel_xy_d.setter
    def psc_vel_xy_d(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_filt_hz(self) -> float:
        """
        the velocity PID's error and derivative filters (Hz; positive and finite; default 5)
        """
    @psc_vel_xy_filt_hz.setter
    def psc_vel_xy_filt_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_i(self) -> float:
        """
        PSC_VELXY_I [PSC_NE_VEL_I] (1/s^2; finite and >= 0 1/s^2; default 1)
        """
    @psc_vel_xy_i.setter
    def psc_vel_xy_i(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_imax_mps2(self) -> float:
        """
        PSC_VELXY_IMAX [PSC_NE_VEL_IMAX] (1000 cm/s^2) (m/s^2; finite and >= 0 m/s^2; default 10)
        """
    @psc_vel_xy_imax_mps2.setter
    def psc_vel_xy_imax_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_xy_p(self) -> float:
        """
        PSC_VELXY_P [PSC_NE_VEL_P] (1/s; finite and >= 0 1/s; default 2)
        """
    @psc_vel_xy_p.setter
    def psc_vel_xy_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_z_filt_hz(self) -> float:
        """
        its error filter (Hz; positive and finite; default 5)
        """
    @psc_vel_z_filt_hz.setter
    def psc_vel_z_filt_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psc_vel_z_p(self) -> float:
        """
        PSC_VELZ_P [PSC_D_VEL_P] (1/s; finite and >= 0 1/s; default 5)
        """
    @psc_vel_z_p.setter
    def psc_vel_z_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_att_tc_s(self) -> float:
        """
        SIM_ATT_TC: the tilt's lag behind the attitude target (s; finite and >= 0 s; default 0.02)
        """
    @sim_att_tc_s.setter
    def sim_att_tc_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_drag_bcoef_kgm2(self) -> float:
        """
        SIM_DRAG_BCOEF: body drag's ballistic coefficient (0: none) (kg/m^2; finite and >= 0 kg/m^2; default 17.2)
        """
    @sim_drag_bcoef_kgm2.setter
    def sim_drag_bcoef_kgm2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_drag_mcoef_per_s(self) -> float:
        """
        SIM_DRAG_MCOEF: rotor momentum drag (1/s; finite and >= 0 1/s; default 0.25)
        """
    @sim_drag_mcoef_per_s.setter
    def sim_drag_mcoef_per_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_rate_hz(self) -> float:
        """
        SIM_RATE_HZ: SITL's physics rate, the turbulence's (its IIR runs per physics step) (Hz; within [100, 10000] Hz; default 1200)
        """
    @sim_rate_hz.setter
    def sim_rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_thr_tc_s(self) -> float:
        """
        SIM_THR_TC: the thrust's lag behind the throttle (s; finite and >= 0 s; default 0.05)
        """
    @sim_thr_tc_s.setter
    def sim_thr_tc_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_wind_dir_rad(self) -> float:
        """
        SIM_WIND_DIR: the direction the wind comes FROM, clockwise from North (SITL: deg, default 180) (rad; within [-2 pi, 2 pi] rad; default 3.14159)
        """
    @sim_wind_dir_rad.setter
    def sim_wind_dir_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_wind_dir_z_rad(self) -> float:
        """
        SIM_WIND_DIR_Z: the wind's elevation (90 deg: a pure updraft) (rad; within [-pi/2, pi/2] rad; default 0)
        """
    @sim_wind_dir_z_rad.setter
    def sim_wind_dir_z_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_wind_spd_mps(self) -> float:
        """
        SIM_WIND_SPD: the mean wind's speed (at sim_wind_t_alt_m and above with SITL's profile) (m/s; within [0, 100] m/s; default 0)
        """
    @sim_wind_spd_mps.setter
    def sim_wind_spd_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_wind_t(self) -> WindProfile:
        """
        SIM_WIND_T: the mean wind's profile with height (default SquareLaw)
        """
    @sim_wind_t.setter
    def sim_wind_t(self, arg0: WindProfile) -> None:
        ...
    @property
    def sim_wind_t_alt_m(self) -> float:
        """
        SIM_WIND_T_ALT: the height of full strength (SquareLaw, Linear) (m; positive and finite; default 60)
        """
    @sim_wind_t_alt_m.setter
    def sim_wind_t_alt_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_wind_t_coef(self) -> float:
        """
        SIM_WIND_T_COEF: Linear: (height - sim_wind_t_alt_m) x this, m/s (1/s; finite; default 0.01)
        """
    @sim_wind_t_coef.setter
    def sim_wind_t_coef(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_wind_turb_mps(self) -> float:
        """
        SIM_WIND_TURB: the turbulence's standard deviation, horizontal and vertical (0: none) (m/s; within [0, 20] m/s; default 0)
        """
    @sim_wind_turb_mps.setter
    def sim_wind_turb_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_accel_mps2(self) -> float:
        """
        WPNAV_ACCEL [WP_ACC]: horizontal shaping's acceleration (m/s^2; positive and finite; default 2.5)
        """
    @wp_accel_mps2.setter
    def wp_accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_accel_z_mps2(self) -> float:
        """
        WPNAV_ACCEL_Z [WP_ACC_Z]: vertical shaping's acceleration (m/s^2; positive and finite; default 1)
        """
    @wp_accel_z_mps2.setter
    def wp_accel_z_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_speed_dn_mps(self) -> float:
        """
        WPNAV_SPEED_DN [WP_SPD_DN] (m/s; positive and finite; default 1.5)
        """
    @wp_speed_dn_mps.setter
    def wp_speed_dn_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_speed_mps(self) -> float:
        """
        WPNAV_SPEED [WP_SPD]: horizontal speed of the position correction (m/s; positive and finite; default 10)
        """
    @wp_speed_mps.setter
    def wp_speed_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wp_speed_up_mps(self) -> float:
        """
        WPNAV_SPEED_UP [WP_SPD_UP] (m/s; positive and finite; default 2.5)
        """
    @wp_speed_up_mps.setter
    def wp_speed_up_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class AutopilotModel:
    """
    ArduCopter's GUIDED in the air and SITL's airframe (C++).
    """
    def __init__(self, config: AutopilotConfig = ...) -> None:
        ...
    def mean_wind_ned(self, height_m: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    def reset(self, pos_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], vel_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], t_s: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Flying at pos_ned with vel_ned, trimmed, GUIDED holding vel_ned.
        """
    def seed_turbulence(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def set_position_velocity(self, pos_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], vel_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> bool:
        """
        A position + velocity setpoint received now.
        """
    def set_velocity(self, vel_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], acc_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> bool:
        """
        A velocity (+ acceleration) setpoint received now.
        """
    def step(self, dt_s: typing.SupportsFloat | typing.SupportsIndex = 0.01) -> None:
        ...
    @property
    def acc_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def ok(self) -> bool:
        ...
    @property
    def pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def time_s(self) -> float:
        ...
    @property
    def vel_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def wind_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class LandingSimStop:
    """
    Why a LandingSim run stopped.
    
    Members:
    
      Running : not stopped
    
      Landed : the controller is Done (contact)
    
      Aborted : the controller gave up (LandingSimResult::reason says why)
    
      TimeLimit : t_max_s reached
    
      BelowDeck : the UAV went below_deck_m below the deck's height off the deck
    
      ContactMissed : on the deck contact_timeout_s without the controller's Done (e.g. hit in a go-around)
    
      ControllerError : engage() or step() returned an error (LandingSimResult::controller_status)
    
      InvalidConfig : the config failed validation (LandingSim::config_check())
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
    the whole landing in closed loop: the controller against the autopilot model
    """
    @staticmethod
    def table() -> ParamTable:
        """
        The table this struct is declared in: its fields' names, units, ranges, defaults and docs.
        """
    def __copy__(self) -> LandingSimConfig:
        ...
    def __deepcopy__(self, memo: dict) -> LandingSimConfig:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Keyword arguments set any field; the rest keep their defaults.
        """
    def __repr__(self) -> str:
        ...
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
        the law's accelerations within the autopilot's (autopilot_reach) (default true)
        """
    @autopilot_reach.setter
    def autopilot_reach(self, arg0: bool) -> None:
        ...
    @property
    def below_deck_m(self) -> float:
        """
        a UAV this far below the deck's height (off the deck): stopped (m; positive and finite; default 0.3)
        """
    @below_deck_m.setter
    def below_deck_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def camera(self) -> CameraConfig:
        """
        the downward camera (body-fixed: tilted with the autopilot model's thrust)
        """
    @camera.setter
    def camera(self, arg0: CameraConfig) -> None:
        ...
    @property
    def camera_fixes(self) -> bool:
        """
        the downward camera's relative fixes given to the controller (default false)
        """
    @camera_fixes.setter
    def camera_fixes(self, arg0: bool) -> None:
        ...
    @property
    def contact_timeout_s(self) -> float:
        """
        on the deck this long without the controller's Done: stopped (s; positive and finite; default 2)
        """
    @contact_timeout_s.setter
    def contact_timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def control_rate_hz(self) -> float:
        """
        the controller's rate (Hz; within [1, 1000] Hz; default 60)
        """
    @control_rate_hz.setter
    def control_rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def controller(self) -> LandingConfig:
        """
        the landing (its control_period_s set from control_rate_hz)
        """
    @controller.setter
    def controller(self, arg0: LandingConfig) -> None:
        ...
    @property
    def deck_gnss(self) -> GnssErrorConfig:
        """
        the deck's receiver: its error on each fix's position, beyond fix_pos_sigma_m
        """
    @deck_gnss.setter
    def deck_gnss(self, arg0: GnssErrorConfig) -> None:
        ...
    @property
    def deck_size_m(self) -> float:
        """
        the deck's side (firmware_sim's SIM_SHIP_DSIZE) (m; positive and finite; default 10)
        """
    @deck_size_m.setter
    def deck_size_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_heading(self) -> bool:
        """
        ... and heading (default true)
        """
    @fix_heading.setter
    def fix_heading(self, arg0: bool) -> None:
        ...
    @property
    def fix_heading_sigma_rad(self) -> float:
        """
        ... heading (rad; finite and >= 0 rad; default 0.002)
        """
    @fix_heading_sigma_rad.setter
    def fix_heading_sigma_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_latency_s(self) -> float:
        """
        from a fix's time to its reception (s; finite and >= 0 s; default 0.1)
        """
    @fix_latency_s.setter
    def fix_latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_pos_sigma_m(self) -> float:
        """
        a fix's 1-sigma noise: position (each axis) (m; finite and >= 0 m; default 0.01)
        """
    @fix_pos_sigma_m.setter
    def fix_pos_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_rate_hz(self) -> float:
        """
        the vehicle's fixes (Hz; within (0, 100] Hz; default 5)
        """
    @fix_rate_hz.setter
    def fix_rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_vel_sigma_mps(self) -> float:
        """
        ... velocity (each axis) (m/s; finite and >= 0 m/s; default 0.01)
        """
    @fix_vel_sigma_mps.setter
    def fix_vel_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fix_velocity(self) -> bool:
        """
        fixes carry the vehicle's velocity ... (default true)
        """
    @fix_velocity.setter
    def fix_velocity(self, arg0: bool) -> None:
        ...
    @property
    def physics_dt_s(self) -> float:
        """
        the autopilot model's and the vehicle's step (firmware_sim's) (s; within [0.0001, 0.1] s; default 0.01)
        """
    @physics_dt_s.setter
    def physics_dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rtk(self) -> RtkBaselineConfig:
        """
        the RTK moving baseline
        """
    @rtk.setter
    def rtk(self, arg0: RtkBaselineConfig) -> None:
        ...
    @property
    def rtk_fixes(self) -> bool:
        """
        the RTK moving baseline's relative fixes given to the controller (default false)
        """
    @rtk_fixes.setter
    def rtk_fixes(self, arg0: bool) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        the noise's seed
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t_max_s(self) -> float:
        """
        the run's time limit (s; within (0, 100000] s; default 300)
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
        """
        ... East (m; finite; default 0)
        """
    @target_east_m.setter
    def target_east_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def target_north_m(self) -> float:
        """
        the vehicle's start, North (m; finite; default 0)
        """
    @target_north_m.setter
    def target_north_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_gnss(self) -> GnssErrorConfig:
        """
        the UAV's: its error on the telemetry's position, beyond uav_pos_sigma_m (the autopilot's frame)
        """
    @uav_gnss.setter
    def uav_gnss(self, arg0: GnssErrorConfig) -> None:
        ...
    @property
    def uav_latency_s(self) -> float:
        """
        from its time to its reception (s; finite and >= 0 s; default 0.03)
        """
    @uav_latency_s.setter
    def uav_latency_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_pos_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the UAV's start, NED, m
        """
    @uav_pos_ned.setter
    def uav_pos_ned(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def uav_pos_sigma_m(self) -> float:
        """
        its 1-sigma noise: position (each axis) (m; finite and >= 0 m; default 0.005)
        """
    @uav_pos_sigma_m.setter
    def uav_pos_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_rate_hz(self) -> float:
        """
        the UAV's telemetry (LOCAL_POSITION_NED) (Hz; within (0, 1000] Hz; default 50)
        """
    @uav_rate_hz.setter
    def uav_rate_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uav_vel_ned(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        its velocity, NED, m/s
        """
    @uav_vel_ned.setter
    def uav_vel_ned(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def uav_vel_sigma_mps(self) -> float:
        """
        ... velocity (each axis) (m/s; finite and >= 0 m/s; default 0.01)
        """
    @uav_vel_sigma_mps.setter
    def uav_vel_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LandingSimResult:
    """
    What a closed-loop landing came to.
    """
    @property
    def bias_est_east_m(self) -> float:
        """
        ... East, m
        """
    @property
    def bias_est_north_m(self) -> float:
        """
        the estimator's beta at the stop (its last cycle), North, m
        """
    @property
    def bias_true_east_m(self) -> float:
        """
        ... East, m
        """
    @property
    def bias_true_north_m(self) -> float:
        """
        the deck receiver's GNSS bias less the UAV's, North, at the stop, m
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
    def camera_frames(self) -> int:
        """
        the camera's frames taken
        """
    @property
    def camera_measured(self) -> int:
        """
        ... that measured the deck
        """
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
    def relative_fixes(self) -> int:
        """
        relative fixes given to the controller (camera and RTK)
        """
    @property
    def relative_used(self) -> int:
        """
        relative fixes the controller's estimator used
        """
    @property
    def reseeds(self) -> int:
        ...
    @property
    def rtk_measured(self) -> int:
        """
        the RTK's vectors measured
        """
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
def autopilot_reach(wp_accel_mps2: typing.SupportsFloat | typing.SupportsIndex, wp_accel_z_mps2: typing.SupportsFloat | typing.SupportsIndex, angle_max_rad: typing.SupportsFloat | typing.SupportsIndex) -> Reach:
    """
    The accelerations an ArduCopter's GUIDED mode gives its own corrections: WP_ACC and 80 % of the lean limit horizontally, WP_ACC_Z vertically (an argument not positive and finite is not known: NaN).
    """
def body_down_axis(roll_rad: typing.SupportsFloat | typing.SupportsIndex, pitch_rad: typing.SupportsFloat | typing.SupportsIndex, yaw_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    The UAV's body down axis in NED from its Euler angles (ZYX, as MAVLink's ATTITUDE).
    """
def body_down_axis_from_thrust(thrust_acc_ned: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    The body down axis from the thrust's acceleration (NED, gravity excluded; its horizontal part g tan(tilt)).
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
def non_finite_field(uav: UavMeasurement) -> str | None:
    """
    The first field of a measurement that is not finite (t_s, pos_ned, vel_ned, age_s), or None: what engage, resume and step refuse with a ValueError.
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
def transition_rule(reason: LandingReason) -> TransitionRule:
    """
    The transition table's row of a reason.
    """
def turning_frame_to_ned(heading_rad: typing.SupportsFloat | typing.SupportsIndex, w: typing.SupportsFloat | typing.SupportsIndex, w_dot: typing.SupportsFloat | typing.SupportsIndex, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], q_dot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], q_ddot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]]:
    """
    A horizontal point (q, q', q'') in a frame at heading_rad turning at w (w' its rate), in NED relative to the frame's origin: (position, velocity, acceleration).
    """
def validate_autopilot_config(config: AutopilotConfig) -> ConfigCheck:
    """
    Validates a AutopilotConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_camera_config(config: CameraConfig) -> ConfigCheck:
    """
    Validates a CameraConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_config(config: GuidanceConfig) -> ConfigCheck:
    """
    Validates a GuidanceConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_final_approach_config(config: FinalApproachConfig) -> ConfigCheck:
    """
    Validates a FinalApproachConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_finish_config(config: FinishConfig) -> ConfigCheck:
    """
    Validates a FinishConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_gnss_error_config(config: GnssErrorConfig) -> ConfigCheck:
    """
    Validates a GnssErrorConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_go_around_config(config: GoAroundConfig) -> ConfigCheck:
    """
    Validates a GoAroundConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_landing_config(config: LandingConfig) -> ConfigCheck:
    """
    Validates a LandingConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_landing_sim_config(config: LandingSimConfig) -> ConfigCheck:
    """
    Validates a LandingSimConfig; names the first bad field (dotted: 'controller.retries').
    """
def validate_law_params(params: LawParams) -> ConfigCheck:
    """
    Validates the parameters of a law evaluation; names the first bad field.
    """
def validate_rtk_baseline_config(config: RtkBaselineConfig) -> ConfigCheck:
    """
    Validates a RtkBaselineConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_sim_config(config: SimConfig) -> ConfigCheck:
    """
    Validates a SimConfig; names the first bad field (dotted: 'initial.r_xy0_m').
    """
def validate_target_estimator_config(config: TargetEstimatorConfig) -> ConfigCheck:
    """
    Validates a TargetEstimatorConfig; names the first bad field (dotted: 'final_approach.shape').
    """
def validate_target_motion(motion: TargetMotion) -> ConfigCheck:
    """
    Validates a TargetMotion; names the first bad field (a segment's as 'segments[2].duration_s').
    """
def validate_xi_predictor_config(config: XiPredictorConfig) -> ConfigCheck:
    """
    Validates a XiPredictorConfig; names the first bad field (dotted: 'final_approach.shape').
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
TRANSITIONS: list
__version__: str = '0.1.0'
