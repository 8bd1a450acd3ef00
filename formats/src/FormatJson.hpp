#pragma once
// The JSON formats' reading helpers (GeoJSON, QGroundControl .plan); internal. Each failure
// throws InputError "SOURCE: key 'KEY': WHAT".

#include <nlohmann/json.hpp>

#include <string>

namespace swarmplan::formatdetail {

using json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& source, const std::string& what);
/// The parsed text, or fail ("not valid JSON: ...").
[[nodiscard]] json parseJson(const std::string& text, const std::string& source);
/// A finite number.
[[nodiscard]] double jsonNumber(const json& v, const std::string& source, const std::string& key);
/// object[name], which must exist; `key` is the object's path for the message.
[[nodiscard]] const json& jsonMember(const json& object, const std::string& name,
                                     const std::string& source, const std::string& key);
/// An integer.
[[nodiscard]] int jsonInteger(const json& v, const std::string& source, const std::string& key);

}  // namespace swarmplan::formatdetail
