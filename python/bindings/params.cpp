// landguide/params.hpp: the tables themselves, for the Python layers that are made from them (scenario keys,
// command-line flags, the parameter reference), and the helpers every binding file uses.
#include <sstream>

#include "tables.hpp"

namespace lgpy {

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

void raise_config_error(const ConfigCheck& check) {
  py::object cls = py::module_::import("landguide._errors").attr("ConfigError");
  py::object err = cls(std::string(check.message), static_cast<int>(check.code), std::string(check.field));
  PyErr_SetObject(cls.ptr(), err.ptr());
  throw py::error_already_set();
}

namespace {

std::string range_text(const Param& p) {
  char text[128];
  return describe_range(p.range, p.unit, text, sizeof(text), p.type == ParamType::Integer);
}

std::string default_text(const Param& p) {
  switch (p.type) {
    case ParamType::Boolean: return p.default_value != 0.0 ? "true" : "false";
    case ParamType::Integer: return std::to_string(static_cast<long long>(p.default_value));
    case ParamType::Choice:
      for (int i = 0; i < p.choice_count; ++i) {
        if (p.choices[i].value == static_cast<int>(p.default_value)) return p.choices[i].name;
      }
      return std::to_string(static_cast<int>(p.default_value));
    case ParamType::Real: break;
  }
  std::ostringstream o;
  o << p.default_value;  // %g: the docstring's, not the value's (Param.default_value keeps every bit)
  return o.str();
}

}  // namespace

std::string field_doc(const Param& p, bool with_range) {
  std::string doc = p.doc;
  std::string detail = p.unit[0] != '\0' ? p.unit : "";
  const bool ranged = with_range && (p.type == ParamType::Real || p.type == ParamType::Integer);
  if (ranged) detail += (detail.empty() ? "" : "; ") + range_text(p);
  if (with_range) detail += (detail.empty() ? "" : "; ") + std::string("default ") + default_text(p);
  return detail.empty() ? doc : doc + " (" + detail + ")";
}

void bind_params(py::module_& m) {
  bind_choice<ParamType>(m, "ParamType", "What a parameter holds.");
  py::class_<ParamRange>(m, "ParamRange", "Where a parameter's value may lie.")
      .def_readonly("min", &ParamRange::min)
      .def_readonly("max", &ParamRange::max)
      .def_readonly("min_open", &ParamRange::min_open)
      .def_readonly("max_open", &ParamRange::max_open)
      .def_readonly("infinite_ok", &ParamRange::infinite_ok, "+inf is allowed (none)")
      .def_property_readonly("text", [](const ParamRange& r) { return r.text != nullptr ? std::string(r.text) : ""; },
                             "how it is written where its numbers would not say it, e.g. '(0, pi/2)'");
  py::class_<ChoiceValue>(m, "ChoiceValue", "One value of a choice.")
      .def_property_readonly("name", [](const ChoiceValue& v) { return std::string(v.name); })
      .def_readonly("value", &ChoiceValue::value)
      .def_property_readonly("doc", [](const ChoiceValue& v) { return std::string(v.doc); });
  py::class_<Param>(m, "Param", "One parameter of a config: declared once, in the core's table.")
      .def_property_readonly("name", [](const Param& p) { return std::string(p.name); })
      .def_readonly("type", &Param::type)
      .def_readonly("default", &Param::default_value, "its default (a choice's or a boolean's as its integer)")
      .def_property_readonly("unit", [](const Param& p) { return std::string(p.unit); }, "'' for none")
      .def_readonly("range", &Param::range)
      .def_property_readonly("range_text", &range_text, "the range in words, e.g. 'positive and finite'")
      .def_property_readonly("default_text", &default_text, "the default as the reference writes it")
      .def_property_readonly("doc", [](const Param& p) { return std::string(p.doc); })
      .def_property_readonly("choices",
                             [](const Param& p) { return std::vector<ChoiceValue>(p.choices, p.choices + p.choice_count); })
      .def_property_readonly("choice_type",
                             [](const Param& p) { return p.choice_type != nullptr ? std::string(p.choice_type) : ""; },
                             "a choice's enum, e.g. 'Scheme'");
  py::class_<ParamTable>(m, "ParamTable", "A config's table: its parameters and sub-configs in declaration order.")
      .def_property_readonly("type_name", [](const ParamTable& t) { return std::string(t.type_name); })
      .def_property_readonly("doc", [](const ParamTable& t) { return std::string(t.doc); })
      .def_property_readonly("params",
                             [](const ParamTable& t) { return std::vector<Param>(t.params, t.params + t.param_count); })
      .def_property_readonly(
          "subs",
          [](const ParamTable& t) {
            py::list subs;
            for (int i = 0; i < t.sub_count; ++i) {
              subs.append(py::make_tuple(std::string(t.subs[i].name),
                                         py::cast(t.subs[i].table, py::return_value_policy::reference),
                                         std::string(t.subs[i].doc)));
            }
            return subs;
          },
          "(name, table, doc) of each sub-config")
      .def_property_readonly(
          "owned",
          [](const ParamTable& t) {
            std::vector<std::string> owned(t.owned, t.owned + t.owned_count);
            return owned;
          },
          "its sub-configs' fields it sets itself (dotted): not its parameters")
      .def("__repr__", [](const ParamTable& t) { return "<ParamTable " + std::string(t.type_name) + ">"; });
  // Result before ConfigCheck, whose code is one (so its signatures name the Python type).
  bind_choice<Result>(m, "Result", "Result codes: 0 is success, negative values are errors.");
  py::class_<ConfigCheck>(m, "ConfigCheck", "What validation found.")
      .def_readonly("code", &ConfigCheck::code, "Result.Ok or Result.ErrorInvalidConfig")
      .def_property_readonly("field", [](const ConfigCheck& c) { return std::string(c.field); },
                             "the offending field, dotted ('final_approach.shape')")
      .def_property_readonly("message", [](const ConfigCheck& c) { return std::string(c.message); }, "why")
      .def("__repr__", [](const ConfigCheck& c) {
        return "ConfigCheck(code=" + std::string(result_name(c.code)) + ", field='" + c.field + "', message='" +
               c.message + "')";
      });
}

}  // namespace lgpy
