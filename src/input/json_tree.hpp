#pragma once
// The scene as a tree. nlohmann's ordered_json keeps the keys in the order of the file, so the
// resolved scene prints in the order the user wrote it.
#include <string>
#include <vector>

#include "nlohmann/json.hpp"

namespace grip {

using Json = nlohmann::ordered_json;

/// Reads a YAML 1.2 scene (yaml-cpp) and returns the tree under the top-level key `scene`.
/// Errors (missing file, empty file, YAML syntax, duplicate key, no `scene` key or a second
/// top-level key) are InputError, one line "FILE:LINE:COLUMN: ..." where there is a place.
Json read_scene_file(const std::string& path);

/// The same for any top-level key (`study` files): the tree under `top`.
Json read_yaml_tree(const std::string& path, const std::string& top);

/// A YAML flow map (`{C10: 5.0e6, model: neo_hookean}`, the value of a --set) as a tree, its
/// scalars typed as in a scene file; `where` names it in errors.
Json parse_yaml_map(const std::string& text, const std::string& where);

/// Applies one `--set KEY=VALUE` override. KEY is a dotted path starting at `scene`; VALUE is a
/// YAML-like scalar (number, true/false, string), a one-line list `[a, b, c]` or a YAML flow
/// map `{k: v, ...}`, which replaces the map at KEY.
void apply_override(Json& scene, const std::string& assignment);

/// Parses a --set value: a scalar (number, true/false, string; quotes keep a number a string) or
/// a one-line list of scalars, in which a real makes every number a real.
Json parse_value(const std::string& text);

/// Short text of a value for messages: numbers, strings in quotes, lists.
std::string describe(const Json& value);

}  // namespace grip
