#include "input/schema.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

SchemaNode& SchemaNode::add(const std::string& key, SchemaNode child) {
  children.emplace_back(key, std::move(child));
  return *this;
}

SchemaNode& SchemaNode::range(double lo, double hi, bool lo_excl, bool hi_excl) {
  min = lo;
  max = hi;
  min_exclusive = lo_excl;
  max_exclusive = hi_excl;
  return *this;
}

namespace {
SchemaNode leaf(SchemaNode::Kind kind, std::string doc, std::optional<Json> def) {
  SchemaNode n;
  n.kind = kind;
  n.doc = std::move(doc);
  n.default_value = std::move(def);
  return n;
}
template <class T>
std::optional<Json> opt(const std::optional<T>& v) {
  return v ? std::optional<Json>(Json(*v)) : std::nullopt;
}
}  // namespace

SchemaNode map_node(std::string doc) {
  return leaf(SchemaNode::Kind::Map, std::move(doc), {});
}
SchemaNode collection_node(std::string doc, SchemaNode entry) {
  SchemaNode n = leaf(SchemaNode::Kind::Collection, std::move(doc), {});
  n.entry = std::make_shared<SchemaNode>(std::move(entry));
  return n;
}
SchemaNode real_node(std::string doc, std::optional<double> def) {
  return leaf(SchemaNode::Kind::Real, std::move(doc), opt(def));
}
SchemaNode int_node(std::string doc, std::optional<long long> def) {
  return leaf(SchemaNode::Kind::Int, std::move(doc), opt(def));
}
SchemaNode bool_node(std::string doc, std::optional<bool> def) {
  return leaf(SchemaNode::Kind::Bool, std::move(doc), opt(def));
}
SchemaNode string_node(std::string doc, std::optional<std::string> def) {
  return leaf(SchemaNode::Kind::String, std::move(doc), opt(def));
}
SchemaNode enum_node(std::string doc, std::vector<std::string> choices,
                     std::optional<std::string> def) {
  SchemaNode n = leaf(SchemaNode::Kind::String, std::move(doc), opt(def));
  n.choices = std::move(choices);
  return n;
}
SchemaNode real_list_node(std::string doc, std::optional<std::vector<double>> def) {
  return leaf(SchemaNode::Kind::RealList, std::move(doc), opt(def));
}
SchemaNode int_list_node(std::string doc, std::optional<std::vector<long long>> def) {
  return leaf(SchemaNode::Kind::IntList, std::move(doc), opt(def));
}
SchemaNode string_list_node(std::string doc, std::optional<std::vector<std::string>> def) {
  return leaf(SchemaNode::Kind::StringList, std::move(doc), opt(def));
}

namespace {

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string range_text(const SchemaNode& n) {
  const bool lo = std::isfinite(n.min), hi = std::isfinite(n.max);
  auto num = [](double v) { return fmt::format("{}", v); };
  if (lo && hi)
    return fmt::format("in {}{}, {}{}", n.min_exclusive ? "(" : "[", num(n.min), num(n.max),
                       n.max_exclusive ? ")" : "]");
  if (lo) return fmt::format("{} {}", n.min_exclusive ? ">" : ">=", num(n.min));
  if (hi) return fmt::format("{} {}", n.max_exclusive ? "<" : "<=", num(n.max));
  return "";
}

void check_range(double v, const SchemaNode& n, const std::string& path) {
  const bool bad_lo = n.min_exclusive ? !(v > n.min) : !(v >= n.min);
  const bool bad_hi = n.max_exclusive ? !(v < n.max) : !(v <= n.max);
  if (bad_lo || bad_hi || !std::isfinite(v))
    throw InputError(fmt::format("{}: must be {} (got {})", path,
                                 std::isfinite(v) ? range_text(n) : "finite", v));
}

void check_choice(const std::string& v, const SchemaNode& n, const std::string& path) {
  if (n.choices.empty()) return;
  for (const auto& c : n.choices)
    if (c == v) return;
  throw InputError(
      fmt::format("{}: must be one of {} (got '{}')", path, join(n.choices, " | "), v));
}

const char* kind_name(SchemaNode::Kind k) {
  switch (k) {
    case SchemaNode::Kind::Map:
      return "a map";
    case SchemaNode::Kind::Collection:
      return "a map of named entries";
    case SchemaNode::Kind::Real:
      return "a number";
    case SchemaNode::Kind::Int:
      return "an integer";
    case SchemaNode::Kind::Bool:
      return "true or false";
    case SchemaNode::Kind::String:
      return "a string";
    case SchemaNode::Kind::RealList:
      return "a list of numbers";
    case SchemaNode::Kind::IntList:
      return "a list of integers";
    case SchemaNode::Kind::StringList:
      return "a list of names";
  }
  return "";
}

void check_size(const Json& v, const SchemaNode& n, const std::string& path) {
  if (n.list_size >= 0 && static_cast<int>(v.size()) != n.list_size)
    throw InputError(fmt::format("{}: must be a list of {} {} (got {} entries: {})", path,
                                 n.list_size,
                                 n.kind == SchemaNode::Kind::StringList ? "names"
                                 : n.kind == SchemaNode::Kind::IntList  ? "integers"
                                                                        : "numbers",
                                 v.size(), v.dump()));
}

}  // namespace

Json validate(const Json& value, const SchemaNode& n, const std::string& path) {
  using K = SchemaNode::Kind;
  auto wrong = [&]() {
    return InputError(
        fmt::format("{}: must be {} (got {})", path, kind_name(n.kind), describe(value)));
  };
  switch (n.kind) {
    case K::Map: {
      if (value.is_null()) return validate(Json::object(), n, path);
      if (!value.is_object()) throw wrong();
      for (auto it = value.begin(); it != value.end(); ++it) {
        bool known = false;
        for (const auto& [key, child] : n.children) known |= (key == it.key());
        if (!known) {
          std::vector<std::string> keys;
          for (const auto& [key, child] : n.children) keys.push_back(key);
          throw InputError(fmt::format("{}.{}: unknown key (expected one of: {})", path, it.key(),
                                       join(keys, ", ")));
        }
      }
      Json out = Json::object();
      for (const auto& [key, child] : n.children) {
        const std::string p = path + "." + key;
        if (value.contains(key)) {
          out[key] = validate(value.at(key), child, p);
        } else if (child.kind == K::Map && !child.optional) {
          out[key] = validate(Json::object(), child, p);
        } else if (child.kind == K::Collection) {
          out[key] = Json::object();
        } else if (child.default_value) {
          out[key] = *child.default_value;
        } else if (child.required) {
          throw InputError(fmt::format("{}: required key is missing ({})", p, child.doc));
        }
      }
      return out;
    }
    case K::Collection: {
      if (value.is_null()) return Json::object();
      if (!value.is_object()) throw wrong();
      Json out = Json::object();
      for (auto it = value.begin(); it != value.end(); ++it)
        out[it.key()] = validate(it.value(), *n.entry, path + "." + it.key());
      return out;
    }
    case K::Real: {
      if (!value.is_number()) throw wrong();
      const double v = value.get<double>();
      check_range(v, n, path);
      return v;
    }
    case K::Int: {
      if (!value.is_number_integer()) throw wrong();
      check_range(static_cast<double>(value.get<long long>()), n, path);
      return value;
    }
    case K::Bool:
      if (!value.is_boolean()) throw wrong();
      return value;
    case K::String:
      // `key:` with nothing after it is YAML's null: take it as the empty string
      if (value.is_null() || (value.is_object() && value.empty()))
        return validate(Json(""), n, path);
      if (!value.is_string()) throw wrong();
      check_choice(value.get<std::string>(), n, path);
      return value;
    case K::RealList: {
      // a single number is not a list; [1, 2] reads as integers: accept them as reals
      if (!value.is_array() || value.empty()) throw wrong();
      check_size(value, n, path);
      Json out = Json::array();
      for (size_t i = 0; i < value.size(); ++i) {
        if (!value[i].is_number()) throw wrong();
        check_range(value[i].get<double>(), n, fmt::format("{}[{}]", path, i));
        out.push_back(value[i].get<double>());
      }
      return out;
    }
    case K::IntList: {
      if (!value.is_array() || value.empty()) throw wrong();
      check_size(value, n, path);
      for (size_t i = 0; i < value.size(); ++i) {
        if (!value[i].is_number_integer()) throw wrong();
        check_range(static_cast<double>(value[i].get<long long>()), n,
                    fmt::format("{}[{}]", path, i));
      }
      return value;
    }
    case K::StringList: {
      // a single name is accepted as a list of one
      if (value.is_string()) return validate(Json::array({value}), n, path);
      if (!value.is_array()) throw wrong();
      check_size(value, n, path);
      for (size_t i = 0; i < value.size(); ++i) {
        if (!value[i].is_string()) throw wrong();
        check_choice(value[i].get<std::string>(), n, fmt::format("{}[{}]", path, i));
      }
      return value;
    }
  }
  throw wrong();
}

namespace {

void markdown(const SchemaNode& n, const std::string& path, std::ostringstream& out) {
  using K = SchemaNode::Kind;
  if (n.kind == K::Map || n.kind == K::Collection) {
    out << "\n### `" << path << "`\n\n" << n.doc << "\n";
    if (n.kind == K::Collection) {
      out << "\nEach entry is named by the user (`" << path << ".<name>`) and has these keys:\n";
      markdown(*n.entry, path + ".<name>", out);
      return;
    }
    bool table = false;
    for (const auto& [key, c] : n.children) {
      if (c.kind == K::Map || c.kind == K::Collection) continue;
      if (!table) {
        out << "\n| key | type | default | allowed | unit | description |\n"
               "|---|---|---|---|---|---|\n";
        table = true;
      }
      std::string allowed = range_text(c);
      if (!c.choices.empty()) allowed = join(c.choices, " \\| ");
      if (c.list_size >= 0)
        allowed += (allowed.empty() ? "" : ", ") + fmt::format("{} entries", c.list_size);
      const std::string def =
          c.default_value ? "`" + c.default_value->dump() + "`" : (c.required ? "required" : "—");
      out << "| `" << key << "` | " << kind_name(c.kind) << " | " << def << " | " << allowed
          << " | " << c.unit << " | " << c.doc << " |\n";
    }
    for (const auto& [key, c] : n.children)
      if (c.kind == K::Map || c.kind == K::Collection) markdown(c, path + "." + key, out);
  }
}

}  // namespace

std::string schema_markdown(const SchemaNode& root, const std::string& root_name) {
  std::ostringstream out;
  out << "# Scene input reference\n\n"
         "Generated by `grip schema` from the schema in `src/input/scene_schema.cpp`; do not edit "
         "by hand.\nA scene is one YAML file with the top-level key `scene`. Unknown keys, wrong "
         "types and out-of-range values are errors (exit code 2) naming the full key path. "
         "Integers are accepted wherever reals are expected. SI units throughout. Any key can be "
         "overridden with `--set scene.a.b=VALUE` (lists as `[1,2,3]`, maps as `{k: v, ...}`, "
         "which replace the map at that key).\n"
         "\n## The YAML accepted\n\n"
         "Scene and study files are YAML 1.2, read with yaml-cpp: one document whose one "
         "top-level key is `scene` (or `study`). Everything YAML offers is accepted, e.g.:\n\n"
         "```yaml\n"
         "scene:\n"
         "  title: \"block # 2\"            # '#' inside quotes is text; after a space it starts "
         "a comment\n"
         "  mesh:\n"
         "    size: [0.02, 0.02,            # a flow list over several lines\n"
         "           0.01]\n"
         "  constraints:\n"
         "    base: &held {nodes: bottom, type: displacement, component: all}   # an anchor\n"
         "    lid:\n"
         "      <<: *held                   # a merge key: the anchor's keys, then these\n"
         "      nodes: top\n"
         "    plate:\n"
         "      nodes: top\n"
         "      type: rigid_plate\n"
         "      fixed:                      # a block list at its key's indentation\n"
         "      - x\n"
         "      - y\n"
         "```\n\n"
         "and lists of lists (`[[4, 4, 2], [8, 8, 4]]`, e.g. the values of a study's sweep). "
         "Plain scalars are typed by the YAML 1.2 core schema: `12` an integer, `1.0`, `1e3`, "
         "`1.0e-4` numbers, `true`/`false` (also `True`, `FALSE`) booleans, `~`, `null` or "
         "nothing at all null (a key with nothing after it is an empty map or the empty string), "
         "`.inf` and `.nan` numbers (which every key refuses), everything else, `yes` and `on` "
         "included, a string. A quoted scalar is a string (`'12'`); the tags `!!str`, `!!int`, "
         "`!!float`, `!!bool`, `!!null` are read, other tags are errors. Maps keep the order of "
         "the file (the named entries of constraints, loads, rigid surfaces and contact pairs "
         "keep it in the resolved scene, whose other keys follow the schema). Errors name the "
         "file, line and column on "
         "one line (exit code 2): YAML syntax (`scene.yaml:3:8: YAML syntax error: illegal map "
         "value`, with a hint when a tab indents a line), a key given twice in one map "
         "(`scene.yaml:4:5: scene.mesh.size: duplicate key 'size' (first at line 3, column "
         "5)`), a quoted string never closed, an alias inside its own anchor, a second document "
         "or a second top-level key. A key indented one level too far out lands in the parent "
         "map, where it is an unknown key (`scene.cells: unknown key (expected one of: ...)`).\n"
         "\n## File paths\n\n"
         "`scene.mesh.file` and `scene.contact.friction.rate_temperature.file` (of every pair) are "
         "relative to "
         "the directory of the scene file (and a study's `study.scene` to the study file); `grip "
         "check` "
         "prints them, and summary.json stores them, made absolute, so that the resolved scene "
         "runs from any directory. `scene.output.directory` (and `--output`) is relative to the "
         "working directory, in the resolved scene too.\n"
         "\n## Sets of the mesh\n\n"
         "The generators `box` and `tapered_block` name the node sets and surfaces `bottom`, "
         "`top`, `xmin`, `xmax`, `ymin`, `ymax` and `sides` (the four side faces), and the "
         "element set `all`. A Gmsh mesh (`generator: gmsh`, .msh 4.1 ASCII, hexahedra) takes "
         "its sets from its physical groups, by name (unnamed groups as `point_<tag>`, "
         "`curve_<tag>`, `surface_<tag>`, `volume_<tag>`): every group of any dimension is a "
         "node set of its nodes (groups of one name merge, each node and face once); a physical "
         "surface is also a "
         "surface of the quads that are faces of the hexahedra (for loads and contact; a quad "
         "that is no hexahedron's face is an error); a physical volume is also an element set "
         "(for scene.parts). Every mesh has the node set and element set `all`. A Gmsh file "
         "without physical groups has no other sets, and the messages that name a missing set "
         "say so.\n";
  markdown(root, root_name, out);
  return out.str();
}

}  // namespace grip
