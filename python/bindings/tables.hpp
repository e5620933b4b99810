// landguide._core — binding from the core's tables: a config's or a record's fields, defaults and docs, and an
// enum's values, are bound from the one table each is declared in (landguide/params.hpp); nothing is retyped here.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "landguide/landguide.hpp"

namespace lgpy {

namespace py = pybind11;
using namespace landguide;

//! A double as Python writes it back (17 significant digits).
std::string fmt(double value);

//! Raises landguide.ConfigError (a ValueError with .code and .field) for a failed check.
[[noreturn]] void raise_config_error(const ConfigCheck& check);

//! Raises ConfigError when check failed.
inline void require(const ConfigCheck& check) {
  if (check.code != Result::Ok) raise_config_error(check);
}

//! The __init__(config) of a class built from a config: the config validated first (ConfigError names the field).
template <typename Class, typename Config>
auto checked_init(ConfigCheck (*validate)(const Config&) noexcept) {
  return py::init([validate](const Config& config) {
    require(validate(config));
    return std::make_unique<Class>(config);
  });
}

//! A field's docstring: its doc, unit, range and default, e.g. "damping ... (1/s; finite and >= 0; default 0.5)".
std::string field_doc(const Param& param, bool with_range);

//! An enum's Python face, its values and their docs from its table (None is None_, a Python keyword).
template <typename E, typename... Extra>
py::enum_<E> bind_choice(py::handle scope, const char* name, const char* doc, const Extra&... extra) {
  py::enum_<E> e(scope, name, doc, extra...);
  for (int i = 0; i < ChoiceTable<E>::count; ++i) {
    const ChoiceValue& v = ChoiceTable<E>::values[i];
    const std::string value_name = std::string(v.name) == "None" ? "None_" : v.name;
    e.value(value_name.c_str(), static_cast<E>(v.value), v.doc);
  }
  return e;
}

namespace detail {
template <typename M>
struct member_value;
template <typename C, typename V>
struct member_value<V C::*> {
  using type = V;
};
template <typename Tuple, std::size_t I>
using member_value_t = typename member_value<std::remove_cv_t<std::tuple_element_t<I, Tuple>>>::type;

template <typename T>
using Members = std::remove_cv_t<decltype(ParamTableOf<T>::members)>;
template <typename T>
using SubMembers = std::remove_cv_t<decltype(ParamTableOf<T>::sub_members)>;
template <typename T>
constexpr std::size_t kParams = static_cast<std::size_t>(ParamTableOf<T>::table.param_count);
template <typename T>
constexpr std::size_t kSubs = static_cast<std::size_t>(ParamTableOf<T>::table.sub_count);

// A keyword-only __init__ with one argument per field, its default the struct's own.
template <typename T, typename Class, std::size_t... I, std::size_t... J>
void def_init(Class& cls, std::index_sequence<I...>, std::index_sequence<J...>) {
  using Tab = ParamTableOf<T>;
  const T defaults{};
  cls.def(py::init([](member_value_t<Members<T>, I>... params, member_value_t<SubMembers<T>, J>... subs) {
            T t{};
            ((t.*std::get<I>(Tab::members) = params), ...);
            ((t.*std::get<J>(Tab::sub_members) = subs), ...);
            return t;
          }),
          py::kw_only(), (py::arg(Tab::params[I].name) = defaults.*std::get<I>(Tab::members))...,
          (py::arg(Tab::subs[J].name) = defaults.*std::get<J>(Tab::sub_members))...,
          "Keyword arguments set fields; the rest keep their defaults.");
}

template <typename T, typename Class, std::size_t... I, std::size_t... J>
void def_fields(Class& cls, bool read_only, bool with_range, std::index_sequence<I...>, std::index_sequence<J...>) {
  using Tab = ParamTableOf<T>;
  if (read_only) {
    (cls.def_readonly(Tab::params[I].name, std::get<I>(Tab::members), field_doc(Tab::params[I], false).c_str()), ...);
  } else {
    (cls.def_readwrite(Tab::params[I].name, std::get<I>(Tab::members),
                       field_doc(Tab::params[I], with_range).c_str()),
     ...);
  }
  (cls.def_readwrite(Tab::subs[J].name, std::get<J>(Tab::sub_members), Tab::subs[J].doc), ...);
}
}  // namespace detail

//! A struct's fields and sub-structs from its table; read_only for an output record.
template <typename T, typename Class>
void bind_fields(Class& cls, bool read_only = false, bool with_range = true) {
  detail::def_fields<T>(cls, read_only, with_range, std::make_index_sequence<detail::kParams<T>>{},
                        std::make_index_sequence<detail::kSubs<T>>{});
}

//! The repr of any bound struct with a table: every field and sub-struct, by name.
template <typename T>
std::string repr_of(const T& value) {
  const ParamTable& table = ParamTableOf<T>::table;
  const py::object self = py::cast(value);
  std::string out = std::string(table.type_name) + "(";
  bool first = true;
  // An enum's value as Scheme.TwoPhase (its str), not <Scheme.TwoPhase: 1>, so the repr reads as Python.
  const auto add = [&](const char* name, bool choice) {
    const py::object field = self.attr(name);
    const py::str text = choice ? py::str(field) : py::repr(field);
    out += (first ? "" : ", ") + std::string(name) + "=" + text.cast<std::string>();
    first = false;
  };
  for (int i = 0; i < table.param_count; ++i) add(table.params[i].name, table.params[i].type == ParamType::Choice);
  for (int i = 0; i < table.sub_count; ++i) add(table.subs[i].name, false);
  return out + ")";
}

//! A class with a struct's fields, sub-structs and table() from its table (its __init__ and __repr__ the caller's).
template <typename T>
py::class_<T> bind_class(py::handle scope, const char* name, const char* doc = nullptr, bool read_only = false) {
  py::class_<T> cls(scope, name, doc != nullptr ? doc : ParamTableOf<T>::table.doc);
  bind_fields<T>(cls, read_only, !read_only);
  cls.def_static("table", []() { return &ParamTableOf<T>::table; }, py::return_value_policy::reference,
                 "The table this struct is declared in: its fields' names, units, ranges, defaults and docs.");
  cls.def("__copy__", [](const T& v) { return T(v); });
  cls.def("__deepcopy__", [](const T& v, const py::dict&) { return T(v); }, py::arg("memo"));
  return cls;
}

//! A config (or a plain record): bind_class, and its keyword-only __init__ and __repr__, all from its table.
template <typename T>
py::class_<T> bind_struct(py::handle scope, const char* name, const char* doc = nullptr, bool read_only = false) {
  py::class_<T> cls = bind_class<T>(scope, name, doc, read_only);
  detail::def_init<T>(cls, std::make_index_sequence<detail::kParams<T>>{},
                      std::make_index_sequence<detail::kSubs<T>>{});
  cls.def("__repr__", [](const T& v) { return repr_of(v); });
  return cls;
}

//! A keyword __init__ for a struct with members beyond its table (extras: their names): each keyword sets the field
//! it names, through its property; an unknown one is a TypeError naming it.
template <typename T, typename Class>
void def_kwargs_init(Class& cls, std::vector<std::string> extras) {
  cls.def(py::init([extras](const py::kwargs& kw) {
            const ParamTable& table = ParamTableOf<T>::table;
            py::object self = py::cast(T{});
            for (const auto& item : kw) {
              const std::string key = py::str(item.first);
              bool known = std::find(extras.begin(), extras.end(), key) != extras.end();
              for (int i = 0; i < table.param_count && !known; ++i) known = key == table.params[i].name;
              for (int i = 0; i < table.sub_count && !known; ++i) known = key == table.subs[i].name;
              if (!known) throw py::type_error(std::string(table.type_name) + " has no field " + key);
              self.attr(key.c_str()) = item.second;
            }
            return self.cast<T>();
          }),
          "Keyword arguments set any field; the rest keep their defaults.");
}

//! A config with its validate function bound beside it as validate_<snake name>.
template <typename T>
py::class_<T> bind_config(py::module_& m, const char* name, ConfigCheck (*validate)(const T&) noexcept,
                          const char* validate_name) {
  py::class_<T> cls = bind_struct<T>(m, name);
  m.def(validate_name, validate, py::arg("config"),
        (std::string("Validates a ") + name + "; names the first bad field (dotted: 'final_approach.shape').").c_str());
  return cls;
}

//! A vehicle fix from its parts, as TargetEstimator.update and LandingController.add_fix take them.
using OptionalVelocity = std::optional<std::array<double, 2>>;
TargetFix make_fix(double received_s, double north_m, double east_m, OptionalVelocity vel_ne_mps,
                   std::optional<double> heading_rad, std::optional<double> age_s, bool relative,
                   std::optional<double> pos_sigma_m);

//! An engagement state as a row of STATE_FIELDS (law.cpp).
void state_row(const EngagementState& state, double* out);

// One binding file per core header; module.cpp calls them in dependency order.
void bind_params(py::module_& m);
void bind_law(py::module_& m);
void bind_gain_selection(py::module_& m);
void bind_guidance(py::module_& m);
void bind_setpoint(py::module_& m);
void bind_motion(py::module_& m);
void bind_engagement(py::module_& m);
void bind_simulator(py::module_& m);
void bind_target_estimator(py::module_& m);
void bind_final_approach(py::module_& m);
void bind_finish(py::module_& m);
void bind_xi_predictor(py::module_& m);
void bind_landing_controller(py::module_& m);
void bind_autopilot_model(py::module_& m);
void bind_landing_sim(py::module_& m);
void bind_sensors(py::module_& m);

}  // namespace lgpy
