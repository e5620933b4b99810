// landguide — parameters declared once.
//
// Every config struct is written as one table: a list macro with a row per field, P(type, name, default, unit,
// range, doc), and a row per sub-config, S(type, name, doc). From that one list come the struct's members and their
// defaults (LANDGUIDE_DECLARE_PARAMS), its range checks (detail::Checker in the sources), the Python fields and
// their docstrings (python/bindings), the scenario keys and the command-line flags (landguide.params) and the
// parameter reference (docs/reference/parameters.md): no layer keeps a copy. As ArduPilot's AP_Param tables and
// PX4's PARAM_DEFINE do, the metadata sits beside the storage.
//
// Choices (enums) are tables too: a list macro with a row per value, V(name, value, doc).
//
// Nothing here allocates or throws; the tables are constexpr data.
#pragma once

#include <limits>
#include <tuple>
#include <type_traits>

#include "landguide/result.hpp"

namespace landguide {

//! What a parameter holds.
#define LANDGUIDE_PARAM_TYPE_VALUES(V)                                                                         \
  V(Real, 0, "a double")                                                                                      \
  V(Integer, 1, "an int")                                                                                     \
  V(Boolean, 2, "a bool")                                                                                     \
  V(Choice, 3, "one of an enum's values (Param::choices)")
enum class ParamType : int {
#define LANDGUIDE_PARAM_TYPE_ENUM_(name, value, doc) name = value,
  LANDGUIDE_PARAM_TYPE_VALUES(LANDGUIDE_PARAM_TYPE_ENUM_)
#undef LANDGUIDE_PARAM_TYPE_ENUM_
};

//! Where a parameter's value may lie: between min and max, each end open or closed. Non-finite values are refused,
//! but +inf where infinite_ok ("inf: none"). text is how the range is written where its numbers would not say it
//! ("(0, pi/2)"), else null.
struct ParamRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  bool infinite_ok = false;
  const char* text = nullptr;
};

//! The ranges the tables use.
namespace range {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ParamRange finite() { return ParamRange{}; }
constexpr ParamRange positive() { return ParamRange{0.0, kInf, true, true, false, nullptr}; }
constexpr ParamRange non_negative() { return ParamRange{0.0, kInf, false, true, false, nullptr}; }
constexpr ParamRange at_least(double lo) { return ParamRange{lo, kInf, false, true, false, nullptr}; }
constexpr ParamRange above(double lo) { return ParamRange{lo, kInf, true, true, false, nullptr}; }
//! (0, inf]: a limit, or +inf for none.
constexpr ParamRange positive_or_inf() { return ParamRange{0.0, kInf, true, false, true, nullptr}; }
constexpr ParamRange open(double lo, double hi, const char* text = nullptr) {
  return ParamRange{lo, hi, true, true, false, text};
}
constexpr ParamRange closed(double lo, double hi, const char* text = nullptr) {
  return ParamRange{lo, hi, false, false, false, text};
}
constexpr ParamRange left_open(double lo, double hi, const char* text = nullptr) {
  return ParamRange{lo, hi, true, false, false, text};
}
//! Booleans and choices: any of their values.
constexpr ParamRange any() { return ParamRange{}; }
}  // namespace range

//! One value of a choice, as the enum names it.
struct ChoiceValue {
  const char* name;  //!< the enum's name, e.g. "TwoPhase"
  int value;         //!< its integer value
  const char* doc;   //!< one line
};

//! One parameter of a config.
struct Param {
  const char* name;            //!< the field's name, e.g. "track_kd"
  ParamType type;              //!< what it holds
  double default_value;        //!< its default (a choice's or a boolean's as its integer)
  const char* unit;            //!< "m", "m/s", "1/s", "rad", ...; "" for none
  ParamRange range;            //!< where its value may lie
  const char* doc;             //!< one line
  const ChoiceValue* choices;  //!< a choice's values (else null)
  int choice_count;
  const char* choice_type;     //!< a choice's enum, e.g. "Scheme" (else null)
};

struct ParamTable;

//! A sub-config a config holds, e.g. LandingConfig's final_approach.
struct SubConfig {
  const char* name;          //!< the field's name
  const ParamTable* table;   //!< the sub-config's own table
  const char* doc;           //!< one line
};

//! A config's table: its parameters and sub-configs in declaration order, and the fields of its sub-configs that
//! it sets itself (LandingConfig sets final_approach.theta_des from the guidance's), which are not its parameters.
struct ParamTable {
  const char* type_name;            //!< e.g. "LandingConfig"
  const char* doc;                  //!< one line
  const Param* params;
  int param_count;
  const SubConfig* subs;
  int sub_count;
  const char* const* owned;         //!< dotted: "final_approach.theta_des"
  int owned_count;
};

//! What validation found: Result::Ok, or Result::ErrorInvalidConfig with the field and a message.
struct ConfigCheck {
  Result code = Result::Ok;  //!< Ok or ErrorInvalidConfig
  char field[64] = {};       //!< dotted name of the offending field, e.g. "multistage.factors.c"
  char message[192] = {};    //!< e.g. "m and n must be odd and co-prime with 0 < n < m, got n=3, m=4"
};

//! A range in words for messages and the reference, e.g. "positive and finite", "within (0, pi/2) rad" (an
//! integer's: ">= 1", "within [0, 100]"); writes at most size bytes (terminated) and returns out.
const char* describe_range(const ParamRange& range, const char* unit, char* out, int size,
                           bool integer = false) noexcept;

//! A choice's values (specialized by LANDGUIDE_DECLARE_CHOICE); empty for other types.
template <typename E>
struct ChoiceTable {
  static constexpr const ChoiceValue* values = nullptr;
  static constexpr int count = 0;
  static constexpr const char* type_name = nullptr;
};

//! A choice value's row of its table (null when the value is not in it).
template <typename E>
constexpr const ChoiceValue* choice_row(E value) noexcept {
  for (int i = 0; i < ChoiceTable<E>::count; ++i) {
    if (ChoiceTable<E>::values[i].value == static_cast<int>(value)) return &ChoiceTable<E>::values[i];
  }
  return nullptr;
}

//! A choice value's short stable name, e.g. "FinalApproach" (unknown when the value is not in the table).
template <typename E>
constexpr const char* choice_name(E value, const char* unknown = "Unknown") noexcept {
  const ChoiceValue* row = choice_row(value);
  return row != nullptr ? row->name : unknown;
}

//! The table of a config type: ParamTableOf<T>::table (specialized by LANDGUIDE_DECLARE_TABLE).
template <typename T>
struct ParamTableOf;
template <typename T>
constexpr const ParamTable& param_table() noexcept {
  return ParamTableOf<T>::table;
}

namespace detail {
template <typename T>
constexpr ParamType param_type_of() {
  if constexpr (std::is_same_v<T, bool>) {
    return ParamType::Boolean;
  } else if constexpr (std::is_enum_v<T>) {
    return ParamType::Choice;
  } else if constexpr (std::is_integral_v<T>) {
    return ParamType::Integer;
  } else {
    static_assert(std::is_same_v<T, double>, "a parameter is a double, an int, a bool or an enum");
    return ParamType::Real;
  }
}
template <typename T>
constexpr double param_default(T value) {
  return static_cast<double>(value);
}
constexpr ParamRange kNoRange{};
inline constexpr const char* kNoneOwned[] = {nullptr};
constexpr int count_owned(const char* const* owned) {
  int n = 0;
  while (owned[n] != nullptr) ++n;
  return n;
}
}  // namespace detail

}  // namespace landguide

// ---- the macros that expand a table --------------------------------------------------------------------------
// A config's list: #define LANDGUIDE_X_PARAMS(P, S) P(double, speed_mps, 0.2, "m/s", range::positive(), "...") ...

//! The members, with their defaults (inside the struct).
#define LANDGUIDE_PARAM_MEMBER_(type, name, def, unit, rng, doc) type name = def;
#define LANDGUIDE_SUB_MEMBER_(type, name, doc) type name{};
#define LANDGUIDE_DECLARE_PARAMS(LIST) LIST(LANDGUIDE_PARAM_MEMBER_, LANDGUIDE_SUB_MEMBER_)

#define LANDGUIDE_PARAM_ROW_(type, name, def, unit, rng, doc)                                                  \
  ::landguide::Param{#name,                                                                                    \
                     ::landguide::detail::param_type_of<type>(),                                               \
                     ::landguide::detail::param_default<type>(def),                                            \
                     unit,                                                                                     \
                     rng,                                                                                      \
                     doc,                                                                                      \
                     ::landguide::ChoiceTable<type>::values,                                                   \
                     ::landguide::ChoiceTable<type>::count,                                                    \
                     ::landguide::ChoiceTable<type>::type_name},
#define LANDGUIDE_SUB_ROW_(type, name, doc) ::landguide::SubConfig{#name, &::landguide::ParamTableOf<type>::table, doc},
#define LANDGUIDE_MEMBER_PTR_(type, name, def, unit, rng, doc) &Self::name,
#define LANDGUIDE_SUB_PTR_(type, name, doc) &Self::name,
#define LANDGUIDE_SKIP_PARAM_(type, name, def, unit, rng, doc)
#define LANDGUIDE_SKIP_SUB_(type, name, doc)
#define LANDGUIDE_COUNT_PARAM_(type, name, def, unit, rng, doc) +1
#define LANDGUIDE_COUNT_SUB_(type, name, doc) +1

//! A config's table, ParamTableOf<T> (at namespace scope in the header, after the struct). OWNED: a constexpr array
//! of the dotted names of its sub-configs' fields it sets itself, ending in nullptr (detail::kNoneOwned: none).
#define LANDGUIDE_DECLARE_TABLE_OWNED(T, LIST, DOC, OWNED)                                                      \
  template <>                                                                                                  \
  struct ParamTableOf<T> {                                                                                     \
    using Self = T;                                                                                            \
    /* the parameters' and the sub-configs' members, in the rows' order (and a null) */                        \
    static constexpr auto members = std::make_tuple(LIST(LANDGUIDE_MEMBER_PTR_, LANDGUIDE_SKIP_SUB_) nullptr); \
    static constexpr auto sub_members = std::make_tuple(LIST(LANDGUIDE_SKIP_PARAM_, LANDGUIDE_SUB_PTR_) nullptr); \
    static constexpr ::landguide::Param params[] = {                                                           \
        LIST(LANDGUIDE_PARAM_ROW_, LANDGUIDE_SKIP_SUB_)::landguide::Param{                                     \
            nullptr, ::landguide::ParamType::Real, 0.0, "", ::landguide::detail::kNoRange, "", nullptr, 0, nullptr}}; \
    static constexpr ::landguide::SubConfig subs[] = {                                                         \
        LIST(LANDGUIDE_SKIP_PARAM_, LANDGUIDE_SUB_ROW_)::landguide::SubConfig{nullptr, nullptr, ""}};          \
    static constexpr ::landguide::ParamTable table{#T,                                                         \
                                                   DOC,                                                        \
                                                   params,                                                     \
                                                   0 LIST(LANDGUIDE_COUNT_PARAM_, LANDGUIDE_SKIP_SUB_),        \
                                                   subs,                                                       \
                                                   0 LIST(LANDGUIDE_SKIP_PARAM_, LANDGUIDE_COUNT_SUB_),        \
                                                   OWNED,                                                      \
                                                   ::landguide::detail::count_owned(OWNED)};                   \
  };
#define LANDGUIDE_DECLARE_TABLE(T, LIST, DOC) LANDGUIDE_DECLARE_TABLE_OWNED(T, LIST, DOC, ::landguide::detail::kNoneOwned)

// A choice's list: #define LANDGUIDE_X_VALUES(V) V(OnePhase, 0, "...") V(TwoPhase, 1, "...")
#define LANDGUIDE_ENUM_VALUE_(name, value, doc) name = value,
#define LANDGUIDE_CHOICE_ROW_(name, value, doc) ::landguide::ChoiceValue{#name, value, doc},
#define LANDGUIDE_CHOICE_COUNT_(name, value, doc) +1
//! The enum's table, ChoiceTable<E> (at namespace scope in the header, after the enum).
#define LANDGUIDE_DECLARE_CHOICE(E, LIST)                                                                      \
  template <>                                                                                                  \
  struct ChoiceTable<E> {                                                                                      \
    static constexpr ::landguide::ChoiceValue rows[] = {LIST(LANDGUIDE_CHOICE_ROW_)};                          \
    static constexpr const ::landguide::ChoiceValue* values = rows;                                            \
    static constexpr int count = 0 LIST(LANDGUIDE_CHOICE_COUNT_);                                              \
    static constexpr const char* type_name = #E;                                                               \
  };

namespace landguide {
LANDGUIDE_DECLARE_CHOICE(Result, LANDGUIDE_RESULT_VALUES)
LANDGUIDE_DECLARE_CHOICE(ParamType, LANDGUIDE_PARAM_TYPE_VALUES)
}  // namespace landguide
