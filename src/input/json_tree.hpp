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

/// Any one-line YAML value (scalar, flow list, flow map) as a tree, typed as in a scene file
/// (the YAML 1.2 core schema: true/True/TRUE, .nan, ~, ...); `key` (the --set key path) names
/// it and its entries in errors: "--set scene.time:1:13: scene.time.end: duplicate key 'end'".
Json parse_yaml_value(const std::string& text, const std::string& key);

/// Applies one `--set KEY=VALUE` override. KEY is a dotted path starting at `scene`; VALUE is a
/// YAML-like scalar (number, true/false, string), a one-line list `[a, b, c]` or a YAML flow
/// map `{k: v, ...}`, which replaces the map at KEY.
void apply_override(Json& scene, const std::string& assignment);

/// Parses a --set value as a scene file's value (parse_yaml_value): a scalar (number, boolean,
/// null, string; quotes keep a number a string; a text that YAML would read as a map or list
/// without braces or brackets, `Block: sliding`, stays one string), a flow list `[a, b]`, in
/// which a real makes every number of a list of numbers a real, or a flow map `{k: v}`.
/// `key` names the value in errors.
Json parse_value(const std::string& text, const std::string& key = "the value");

/// Short text of a value for messages: numbers, strings in quotes, lists.
std::string describe(const Json& value);

}  // namespace grip
