#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace crashsweep::cli {

/// `text` with the five characters HTML and XML give meaning to written as character
/// references, for element content and quoted attribute values alike.
std::string markup_escaped(std::string_view text);

/// `value` as a script may hold it inside an HTML page: JSON with "</" written "<\/", so that no
/// string in it can end the script element.
std::string script_json(const nlohmann::ordered_json& value);

}  // namespace crashsweep::cli
