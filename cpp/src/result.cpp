#include "landguide/result.hpp"

#include "landguide/params.hpp"

namespace landguide {

const char* result_name(Result result) noexcept { return choice_name(result, "ErrorUnknown"); }

const char* result_message(Result result) noexcept {
  const ChoiceValue* row = choice_row(result);
  return row != nullptr ? row->doc : "unknown result code";
}

}  // namespace landguide
