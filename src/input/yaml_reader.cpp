// Reads the YAML scene with Teuchos' parser (the scene format of docs/input.md) and converts
// the ParameterList to a JSON tree; Teuchos' multi-line exception texts become one line.
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_YamlParameterListCoreHelpers.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/error.hpp"
#include "fmt/format.h"
#include "input/json_tree.hpp"

namespace grip {

namespace {

Json to_json(const Teuchos::ParameterList& list, const std::string& path) {
  Json out = Json::object();
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const Teuchos::ParameterEntry& e = list.entry(it);
    if (e.isList()) {
      out[name] = to_json(Teuchos::getValue<Teuchos::ParameterList>(e), path + "." + name);
    } else if (e.isType<int>()) {
      out[name] = Teuchos::getValue<int>(e);
    } else if (e.isType<long long>()) {
      out[name] = Teuchos::getValue<long long>(e);
    } else if (e.isType<double>()) {
      out[name] = Teuchos::getValue<double>(e);
    } else if (e.isType<bool>()) {
      out[name] = Teuchos::getValue<bool>(e);
    } else if (e.isType<std::string>()) {
      out[name] = Teuchos::getValue<std::string>(e);
    } else if (e.isType<Teuchos::Array<int>>()) {
      Json a = Json::array();
      for (int v : Teuchos::getValue<Teuchos::Array<int>>(e)) a.push_back(v);
      out[name] = a;
    } else if (e.isType<Teuchos::Array<long long>>()) {
      Json a = Json::array();
      for (long long v : Teuchos::getValue<Teuchos::Array<long long>>(e)) a.push_back(v);
      out[name] = a;
    } else if (e.isType<Teuchos::Array<double>>()) {
      Json a = Json::array();
      for (double v : Teuchos::getValue<Teuchos::Array<double>>(e)) a.push_back(v);
      out[name] = a;
    } else if (e.isType<Teuchos::Array<std::string>>()) {
      Json a = Json::array();
      for (const auto& v : Teuchos::getValue<Teuchos::Array<std::string>>(e)) a.push_back(v);
      out[name] = a;
    } else {
      throw InputError(
          fmt::format("{}.{}: value of a type grip does not read (expected a number, "
                      "a string, true/false, a map or a one-line list of scalars)",
                      path, name));
    }
  }
  return out;
}

// Teuchos says e.g. "Parser failure at line 3 column 1 of f.yaml\nExpected one of {',', ]}\n..."
// or ends with the reason after a "Throw test" block. Keep the line and the reason.
std::string one_line(const std::string& path, const std::string& what) {
  std::smatch m;
  std::string location;
  static const std::regex where(R"(at line (\d+) column (\d+))");
  static const std::regex where2(R"(\(line (\d+) column (\d+))");
  if (std::regex_search(what, m, where) || std::regex_search(what, m, where2))
    location = fmt::format(":{}:{}", m[1].str(), m[2].str());
  // The reason: Teuchos' text without its bookkeeping (source line, caret, throw location).
  std::istringstream in(what);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.pop_back();
    lines.push_back(l);
  }
  auto is_caret = [](const std::string& l) {
    return l.find_first_not_of(' ') != std::string::npos &&
           l.find_first_not_of(' ') == l.find('^') && l.size() == l.find('^') + 1;
  };
  std::string reason;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const bool bookkeeping =
        l.empty() || l == "\"" || is_caret(l) || (i + 1 < lines.size() && is_caret(lines[i + 1])) ||
        l.find("Parser failure") != std::string::npos || l.find(".cpp:") != std::string::npos ||
        l.find("Throw number") == 0 || l.find("Throw test") == 0 || l.find("Lexer text") == 0 ||
        l.find("Parser was in state") == 0 || l.find("Could not tokenize") != std::string::npos;
    if (!bookkeeping) reason += (reason.empty() ? "" : " ") + l;
  }
  if (reason.empty()) reason = "cannot parse";
  return fmt::format("{}{}: YAML syntax error: {}", path, location, reason);
}

}  // namespace

Json read_yaml_tree(const std::string& path, const std::string& top) {
  if (std::filesystem::is_directory(path))
    throw InputError(fmt::format("{}: is a directory, not a {} file", path, top));
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open {} file (no such file?)", path, top));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  bool blank = true;
  {
    std::istringstream lines(text);
    std::string l;
    while (std::getline(lines, l)) {
      const size_t p = l.find_first_not_of(" \t\r");
      if (p != std::string::npos && l[p] != '#') blank = false;
    }
  }
  if (blank)
    throw InputError(
        fmt::format("{}: the file is empty (expected a top-level key '{}')", path, top));
  Teuchos::RCP<Teuchos::ParameterList> list;
  try {
    list = Teuchos::getParametersFromYamlString(text);
  } catch (const std::exception& e) {
    throw InputError(one_line(path, e.what()));
  }
  if (list->name() != top)
    throw InputError(
        fmt::format("{}: the top-level key must be '{}' (got '{}')", path, top, list->name()));
  return to_json(*list, top);
}

Json read_scene_file(const std::string& path) {
  return read_yaml_tree(path, "scene");
}

}  // namespace grip
