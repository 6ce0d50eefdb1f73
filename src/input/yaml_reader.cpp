// Reads a scene or study file as YAML 1.2 with yaml-cpp and converts it to a JSON tree.
// Plain scalars are typed by the YAML 1.2 core schema (null, true/false, integers, reals,
// everything else a string); quoted scalars are strings. Maps keep the file's key order; a
// duplicate key, a non-scalar key, an unknown tag or a second document is an error naming the
// file, line and column. Merge keys (`<<: *anchor`) are applied here (yaml-cpp leaves them as
// ordinary keys): the map's own keys win over the merged ones, earlier merged maps over later.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <regex>
#include <sstream>

#include "common/error.hpp"
#include "fmt/format.h"
#include "input/json_tree.hpp"

namespace grip {

namespace {

constexpr int kMaxDepth = 200;          // deeper nesting is an alias cycle or not a scene
constexpr long kMaxNodes = 10'000'000;  // aliases of aliases may expand exponentially

const char* kTagStr = "tag:yaml.org,2002:str";
const char* kTagInt = "tag:yaml.org,2002:int";
const char* kTagFloat = "tag:yaml.org,2002:float";
const char* kTagBool = "tag:yaml.org,2002:bool";
const char* kTagNull = "tag:yaml.org,2002:null";
const char* kTagMap = "tag:yaml.org,2002:map";
const char* kTagSeq = "tag:yaml.org,2002:seq";

class Converter {
 public:
  Converter(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}

  [[noreturn]] void fail(const YAML::Mark& m, const std::string& what) const {
    if (m.is_null()) throw InputError(fmt::format("{}: {}", file_, what));
    throw InputError(fmt::format("{}:{}:{}: {}", file_, m.line + 1, m.column + 1, what));
  }

  Json node(const YAML::Node& n, const std::string& path, int depth) {
    if (depth > kMaxDepth)
      fail(n.Mark(), fmt::format("{}: nested deeper than {} levels", short_path(path), kMaxDepth));
    if (n.IsMap() || n.IsSequence()) {
      for (const auto& a : open_)
        if (a.is(n))
          fail(n.Mark(), fmt::format("{}: an alias refers to a map or list that contains it",
                                     short_path(path)));
    }
    if (++count_ > kMaxNodes)
      fail(n.Mark(),
           fmt::format("{}: more than {} values after expanding aliases", path, kMaxNodes));
    switch (n.Type()) {
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        return nullptr;
      case YAML::NodeType::Scalar:
        return scalar(n, path);
      case YAML::NodeType::Sequence: {
        check_tag(n, kTagSeq, "a sequence", path);
        open_.push_back(n);
        Json out = Json::array();
        size_t i = 0;
        for (const auto& item : n)
          out.push_back(node(item, fmt::format("{}[{}]", path, i++), depth + 1));
        open_.pop_back();
        return out;
      }
      case YAML::NodeType::Map: {
        open_.push_back(n);
        Json out = map(n, path, depth);
        open_.pop_back();
        return out;
      }
    }
    fail(n.Mark(), path + ": value of an unknown kind");
  }

 private:
  // a key path for a message: its first and last levels when it is long
  static std::string short_path(const std::string& p) {
    return p.size() <= 80 ? p : p.substr(0, 40) + " ... " + p.substr(p.size() - 35);
  }

  void check_tag(const YAML::Node& n, const char* allowed, const char* kind,
                 const std::string& path) const {
    const std::string& t = n.Tag();
    if (t.empty() || t == "?" || t == "!" || t == allowed) return;
    fail(n.Mark(), fmt::format("{}: tag '{}' is not read on {} (grip reads !!str, !!int, "
                               "!!float, !!bool, !!null, !!map, !!seq)",
                               path, t, kind));
  }

  // The key of a map entry: a scalar, taken as its text.
  std::string key_of(const YAML::Node& k, const std::string& path) const {
    if (!k.IsScalar())
      fail(k.Mark(), fmt::format("{}: a map key must be a plain name (got a {})", path,
                                 k.IsMap()        ? "map"
                                 : k.IsSequence() ? "sequence"
                                                  : "null key"));
    if (k.Tag() == "!") check_closed(k, path);
    return k.Scalar();
  }

  static bool is_merge_key(const YAML::Node& k) {
    return k.IsScalar() && k.Tag() == "?" && k.Scalar() == "<<";
  }

  Json map(const YAML::Node& n, const std::string& path, int depth) {
    check_tag(n, kTagMap, "a map", path);
    Json out = Json::object();
    std::vector<std::pair<std::string, YAML::Mark>> seen;  // own keys and where they are
    const YAML::Node* merge = nullptr;
    YAML::Mark merge_mark;
    std::vector<YAML::Node> keep;  // the merge value (iterators yield temporaries)
    for (const auto& kv : n) {
      const YAML::Node k = kv.first;
      if (is_merge_key(k)) {
        if (merge)
          fail(k.Mark(), fmt::format("{}: a second merge key '<<' (first at line {}; merge "
                                     "several maps with '<<: [*a, *b]')",
                                     path, merge_mark.line + 1));
        keep.push_back(kv.second);
        merge = &keep.back();
        merge_mark = k.Mark();
        continue;
      }
      const std::string key = key_of(k, path);
      const std::string p = path.empty() ? key : path + "." + key;
      for (const auto& [s, m] : seen)
        if (s == key)
          fail(k.Mark(), fmt::format("{}: duplicate key '{}' (first at line {}, column {})", p, key,
                                     m.line + 1, m.column + 1));
      seen.emplace_back(key, k.Mark());
      out[key] = node(kv.second, p, depth + 1);
    }
    if (merge) {
      // `<<: *a` or `<<: [*a, *b]`: keys not given here, the first map that has one wins
      std::vector<YAML::Node> sources;
      if (merge->IsMap()) {
        sources.push_back(*merge);
      } else if (merge->IsSequence()) {
        for (const auto& s : *merge) sources.push_back(s);
      }
      if (sources.empty())
        fail(merge_mark, fmt::format("{}.<<: the merge key takes a map or a list of maps", path));
      Json merged = Json::object();
      for (const auto& s : sources) {
        if (!s.IsMap())
          fail(s.Mark(), fmt::format("{}.<<: the merge key takes a map or a list of maps", path));
        const Json m = map(s, path, depth + 1);
        for (auto e = m.begin(); e != m.end(); ++e)
          if (!merged.contains(e.key())) merged[e.key()] = e.value();
      }
      // merged keys first (in their order), then the map's own: a map that overrides a key
      // of its anchor keeps the anchor's order for it
      Json result = Json::object();
      for (auto e = merged.begin(); e != merged.end(); ++e)
        result[e.key()] = out.contains(e.key()) ? out.at(e.key()) : e.value();
      for (auto e = out.begin(); e != out.end(); ++e)
        if (!result.contains(e.key())) result[e.key()] = e.value();
      return result;
    }
    return out;
  }

  static bool core_null(const std::string& s) {
    return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
  }
  static int core_bool(const std::string& s) {
    if (s == "true" || s == "True" || s == "TRUE") return 1;
    if (s == "false" || s == "False" || s == "FALSE") return 0;
    return -1;
  }

  // YAML 1.2 core schema: [-+]?[0-9]+, 0o[0-7]+, 0x[0-9a-fA-F]+
  std::optional<Json> core_int(const std::string& s, const YAML::Node& n,
                               const std::string& path) const {
    static const std::regex dec("[-+]?[0-9]+"), oct("0o[0-7]+"), hex("0x[0-9a-fA-F]+");
    int base = 0;
    std::string digits = s;
    if (std::regex_match(s, dec)) {
      base = 10;
    } else if (std::regex_match(s, oct)) {
      base = 8;
      digits = s.substr(2);
    } else if (std::regex_match(s, hex)) {
      base = 16;
      digits = s.substr(2);
    } else {
      return std::nullopt;
    }
    errno = 0;
    const long long v = std::strtoll(digits.c_str(), nullptr, base);
    if (errno == ERANGE)
      fail(n.Mark(), fmt::format("{}: integer {} is out of range (at most {} in magnitude)", path,
                                 s, std::numeric_limits<long long>::max()));
    return Json(v);
  }

  // YAML 1.2 core schema: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?, .inf, .nan
  static std::optional<Json> core_float(const std::string& s) {
    static const std::regex num(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
    static const std::regex inf(R"([-+]?\.(inf|Inf|INF))"), nan(R"(\.(nan|NaN|NAN))");
    if (std::regex_match(s, num)) return Json(std::strtod(s.c_str(), nullptr));
    if (std::regex_match(s, inf))
      return Json(s[0] == '-' ? -std::numeric_limits<double>::infinity()
                              : std::numeric_limits<double>::infinity());
    if (std::regex_match(s, nan)) return Json(std::numeric_limits<double>::quiet_NaN());
    return std::nullopt;
  }

  // yaml-cpp 0.7 takes a quoted string that is never closed to the end of the file: find its
  // closing quote in the text
  void check_closed(const YAML::Node& n, const std::string& path) const {
    const YAML::Mark m = n.Mark();
    if (m.is_null() || m.pos < 0 || static_cast<size_t>(m.pos) >= text_.size()) return;
    const char q = text_[m.pos];
    if (q != '"' && q != '\'') return;  // a block scalar (| or >), or a shifted position
    for (size_t i = m.pos + 1; i < text_.size(); ++i) {
      if (q == '"' && text_[i] == '\\') {
        ++i;
      } else if (text_[i] == q) {
        if (q == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
          ++i;  // '' inside single quotes
        } else {
          return;
        }
      }
    }
    fail(m, fmt::format("{}: YAML syntax error: the quoted string is not closed", path));
  }

  Json scalar(const YAML::Node& n, const std::string& path) const {
    const std::string& s = n.Scalar();
    const std::string& tag = n.Tag();
    if (tag == "!") check_closed(n, path);
    if (tag == "!" || tag == kTagStr) return s;  // quoted, or !!str
    if (tag == "?") {                            // plain: the core schema decides
      if (core_null(s)) return nullptr;
      if (const int b = core_bool(s); b >= 0) return b == 1;
      if (auto i = core_int(s, n, path)) return *i;
      if (auto d = core_float(s)) return *d;
      return s;
    }
    auto bad = [&](const char* what) {
      fail(n.Mark(), fmt::format("{}: '{}' is not {} (tag {})", path, s, what, tag));
    };
    if (tag == kTagNull) {
      if (!core_null(s)) bad("null");
      return nullptr;
    }
    if (tag == kTagBool) {
      const int b = core_bool(s);
      if (b < 0) bad("true or false");
      return b == 1;
    }
    if (tag == kTagInt) {
      if (auto i = core_int(s, n, path)) return *i;
      bad("an integer");
    }
    if (tag == kTagFloat) {
      if (auto d = core_float(s)) return Json(d->get<double>());
      if (auto i = core_int(s, n, path)) return Json(static_cast<double>(i->get<long long>()));
      bad("a number");
    }
    check_tag(n, kTagStr, "a scalar", path);
    return s;
  }

  std::string file_;
  const std::string& text_;
  long count_ = 0;
  std::vector<YAML::Node> open_;  // the maps and lists being converted, outermost first
};

// yaml-cpp's message for a tab in the indentation does not say so
std::string tab_hint(const std::string& text, int line) {
  std::istringstream in(text);
  std::string l;
  for (int i = 0; i <= line && std::getline(in, l); ++i) {
    if (i != line) continue;
    const size_t p = l.find_first_not_of(" \t");
    if (l.substr(0, p).find('\t') != std::string::npos)
      return " (a tab in the indentation: YAML indents with spaces)";
  }
  return "";
}

}  // namespace

namespace {

// Offset of the first byte that does not belong to a well-formed UTF-8 sequence (npos: none):
// the scene's strings go into JSON (summary.json, messages), which is UTF-8 only.
size_t first_invalid_utf8(const std::string& text) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const unsigned c = b[i];
    size_t len = 0;
    unsigned min = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      len = 2, min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3, min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4, min = 0x10000;
    } else {
      return i;
    }
    if (i + len > n) return i;
    unsigned cp = c & (0xFF >> (len + 1));
    for (size_t k = 1; k < len; ++k) {
      if ((b[i + k] & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (b[i + k] & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += len;
  }
  return std::string::npos;
}

}  // namespace

Json read_yaml_tree(const std::string& path, const std::string& top) {
  if (std::filesystem::is_directory(path))
    throw InputError(fmt::format("{}: is a directory, not a {} file", path, top));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open {} file (no such file?)", path, top));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const size_t bad = first_invalid_utf8(text);
  if (bad != std::string::npos) {
    const size_t line_start = text.rfind('\n', bad == 0 ? 0 : bad - 1);
    const size_t col = line_start == std::string::npos ? bad + 1 : bad - line_start;
    throw InputError(
        fmt::format("{}:{}:{}: not UTF-8 text (byte 0x{:02X}); save the file as "
                    "UTF-8",
                    path, 1 + std::count(text.begin(), text.begin() + bad, '\n'), col,
                    static_cast<unsigned char>(text[bad])));
  }
  const std::string empty =
      fmt::format("{}: the file is empty (expected a top-level key '{}')", path, top);
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    // ParserException (syntax, undefined alias) and the depth guard: one line with the place
    Converter c(path, text);
    c.fail(e.mark, "YAML syntax error: " + e.msg + tab_hint(text, e.mark.line));
  }
  if (docs.empty() || (docs.size() == 1 && docs[0].IsNull())) throw InputError(empty);
  Converter c(path, text);
  if (docs.size() > 1)
    c.fail(docs[1].Mark(), fmt::format("a second YAML document (a {} file is one document)", top));
  const YAML::Node& root = docs[0];
  if (!root.IsMap())
    c.fail(root.Mark(), fmt::format("the file must be a map with the one top-level key '{}'", top));
  // the top level: exactly one key, `top`
  const YAML::Node* value = nullptr;
  std::vector<YAML::Node> keep;
  for (const auto& kv : root) {
    const YAML::Node k = kv.first;
    const std::string key = k.IsScalar() ? k.Scalar() : std::string("(not a name)");
    if (!value && key != top)
      c.fail(k.Mark(), fmt::format("the top-level key must be '{}' (got '{}')", top, key));
    if (value)
      c.fail(k.Mark(), fmt::format("a second top-level key '{}' (a {} file has the one top-level "
                                   "key '{}')",
                                   key, top, top));
    keep.push_back(kv.second);
    value = &keep.back();
  }
  if (!value) throw InputError(empty);
  Json out = c.node(*value, top, 1);
  return out.is_null() ? Json::object() : out;
}

Json parse_yaml_value(const std::string& text, const std::string& key) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const char* kind = !text.empty() && text.front() == '{'   ? "map"
                       : !text.empty() && text.front() == '[' ? "list"
                                                              : "value";
    throw InputError(fmt::format("malformed {} '{}': {}", kind, text, e.msg));
  }
  Converter c("--set " + key, text);
  return c.node(n, key, 1);
}

Json read_scene_file(const std::string& path) {
  return read_yaml_tree(path, "scene");
}

}  // namespace grip
