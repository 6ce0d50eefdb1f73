// Unit tests of src/input (and the reference checks of scene assembly): every user-facing
// error message of the scene reader, the --set parser, the schema validation and the
// assembly-time checks of run_scene is provoked by a small scene and matched by its text (key
// path and key words). Valid counterparts show that each check rejects only what it should:
// integers for reals, defaults filled in, the example scene resolving, the schema reference
// naming every key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "input/json_tree.hpp"
#include "input/schema.hpp"

namespace {

namespace fs = std::filesystem;
using grip::Json;

fs::path tmp_dir() {
  const fs::path dir = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "input";
  fs::create_directories(dir);
  return dir;
}

/// Writes `text` to <tmp>/<name> and returns the path.
std::string write_file(const std::string& name, const std::string& text) {
  const fs::path p = tmp_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string example_path() {
  return GRIP_SOURCE_DIR "/inputs/examples/block_compress.yaml";
}

/// The text of the InputError thrown by f, or a marker that says what happened instead.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const grip::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<not an InputError: ") + e.what() + ">";
  }
  return "<no error>";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
bool starts(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}
bool one_line(const std::string& text) {
  return text.find('\n') == std::string::npos;
}

#define EXPECT_HAS(msg, part) EXPECT_TRUE(has(msg, part)) << "message: " << (msg)
#define EXPECT_STARTS(msg, prefix) EXPECT_TRUE(starts(msg, prefix)) << "message: " << (msg)

// A scene that runs: a 2 x 2 x 2 box held at the bottom, a few steps. Tests insert their
// entries into it through its placeholders.
std::string small_scene(const std::string& mesh_extra = "", const std::string& material = "",
                        const std::string& constraints =
                            "    base: {nodes: bottom, type: displacement, component: all}\n",
                        const std::string& tail = "") {
  return "scene:\n"
         "  mesh:\n"
         "    size: [0.01, 0.01, 0.01]\n"
         "    cells: [2, 2, 2]\n" +
         mesh_extra + "  material:\n    density: 1000\n" + material + "  constraints:\n" +
         constraints + "  time: {end: 1.0e-5, max_steps: 1000}\n" + tail;
}

// Reading, validating and running a scene given as text; each returns the InputError text.
std::string read_error(const std::string& name, const std::string& text) {
  const std::string path = write_file(name, text);
  return error_of([&] { grip::read_scene_file(path); });
}
std::string validate_error(const std::string& name, const std::string& text) {
  const std::string path = write_file(name, text);
  return error_of([&] { grip::resolve_scene(grip::read_scene_file(path)); });
}
std::string run_error(const std::string& name, const std::string& text,
                      const std::vector<std::string>& sets = {}) {
  const std::string path = write_file(name, text);
  return error_of([&] {
    Json scene = grip::read_scene_file(path);
    for (const auto& s : sets) grip::apply_override(scene, s);
    grip::RunOptions opt;
    opt.write_files = false;
    opt.scene_dir = tmp_dir().string();
    grip::run_scene(grip::resolve_scene(scene), opt);
  });
}
/// --set applied to the example scene, then validation.
std::string set_error(const std::string& assignment) {
  return error_of([&] {
    Json scene = grip::read_scene_file(example_path());
    grip::apply_override(scene, assignment);
    grip::resolve_scene(scene);
  });
}

// ---------------------------------------------------------------------------------------------
// Reading the file

TEST(ReadScene, MissingFileIsNamed) {
  const std::string path = (tmp_dir() / "does_not_exist.yaml").string();
  fs::remove(path);
  EXPECT_EQ(error_of([&] { grip::read_scene_file(path); }),
            path + ": cannot open scene file (no such file?)");
}

TEST(ReadScene, EmptyFile) {
  const std::string path = write_file("empty.yaml", "");
  EXPECT_EQ(error_of([&] { grip::read_scene_file(path); }),
            path + ": the file is empty (expected a top-level key 'scene')");
}

TEST(ReadScene, OnlyCommentsAndBlankLinesIsEmpty) {
  const std::string path = write_file("comments.yaml", "# a comment\n\n   # another\n  \t\n");
  EXPECT_EQ(error_of([&] { grip::read_scene_file(path); }),
            path + ": the file is empty (expected a top-level key 'scene')");
}

TEST(ReadScene, TopLevelKeyMustBeScene) {
  const std::string path = write_file("not_scene.yaml", "simulation:\n  title: x\n");
  EXPECT_EQ(error_of([&] { grip::read_scene_file(path); }),
            path + ":1:1: the top-level key must be 'scene' (got 'simulation')");
}

TEST(ReadScene, SecondTopLevelKeyIsAnError) {
  const std::string path = write_file("two_top.yaml", "scene:\n  title: x\nother:\n  a: 1\n");
  EXPECT_EQ(error_of([&] { grip::read_scene_file(path); }),
            path +
                ":3:1: a second top-level key 'other' (a scene file has the one top-level key "
                "'scene')");
}

TEST(ReadScene, SyntaxErrorNamesFileAndLine) {
  // a stray '}' on line 3
  std::string path = write_file("syntax1.yaml",
                                "scene:\n  title: x\n  mesh: {size: [1, 2, 3]}}\n"
                                "  time: {end: 1}\n");
  std::string msg = error_of([&] { grip::read_scene_file(path); });
  EXPECT_EQ(msg, path + ":3:26: YAML syntax error: illegal flow end");
  // a key indented under a scalar on line 3
  path = write_file("syntax2.yaml", "scene:\n  title: x\n    bad: 3\n  time: {end: 1}\n");
  msg = error_of([&] { grip::read_scene_file(path); });
  EXPECT_EQ(msg, path + ":3:8: YAML syntax error: illegal map value");
  // an unclosed flow sequence (a flow list may span lines: the error is where it cannot go on)
  path = write_file("syntax3.yaml", "scene:\n  title: x\n  mesh: [1\n  time: {end: 1}\n");
  msg = error_of([&] { grip::read_scene_file(path); });
  EXPECT_EQ(msg, path + ":4:7: YAML syntax error: end of sequence flow not found");
}

TEST(ReadScene, DuplicateKeyIsAnError) {
  const std::string path = write_file("duplicate.yaml",
                                      "scene:\n  mesh:\n    size: [1, 1, 1]\n    size: [2, 2, 2]\n"
                                      "  time: {end: 1}\n");
  EXPECT_EQ(error_of([&] { grip::read_scene_file(path); }),
            path + ":4:5: scene.mesh.size: duplicate key 'size' (first at line 3, column 5)");
}

TEST(ReadScene, NestedListWhereNumbersAreExpected) {
  // a list of lists reads (tests/unit/test_yaml.cpp); the schema refuses it for mesh.size
  EXPECT_EQ(validate_error("two_d.yaml", "scene:\n  mesh: {size: [[1, 2], [3, 4], [5, 6]]}\n"),
            "scene.mesh.size: must be a list of numbers (got [[1,2],[3,4],[5,6]])");
}

TEST(ReadScene, ReadsTypesAsYamlDoes) {
  const std::string path =
      write_file("types.yaml",
                 "scene:\n  title: hello world\n  mesh: {size: [1, 2.5, 3], cells: [1, 2, 3]}\n"
                 "  thermal: {enabled: true}\n  time: {end: 1.0e-3, max_steps: 7}\n");
  const Json s = grip::read_scene_file(path);
  EXPECT_EQ(s.at("title"), "hello world");
  EXPECT_TRUE(s.at("mesh").at("cells")[0].is_number_integer());
  EXPECT_TRUE(s.at("mesh").at("size")[0].is_number_integer());  // each scalar typed alone
  EXPECT_TRUE(s.at("mesh").at("size")[1].is_number_float());
  EXPECT_EQ(s.at("mesh").at("size")[1].get<double>(), 2.5);
  EXPECT_EQ(s.at("thermal").at("enabled"), true);
  EXPECT_EQ(s.at("time").at("end").get<double>(), 1.0e-3);
  EXPECT_TRUE(s.at("time").at("max_steps").is_number_integer());
}

// ---------------------------------------------------------------------------------------------
// Validation against the schema

TEST(Validate, UnknownKeyAtEveryDepth) {
  std::string msg = validate_error("unknown1.yaml", "scene:\n  foo: 1\n");
  EXPECT_STARTS(msg, "scene.foo: unknown key (expected one of: title, mesh, material");
  EXPECT_HAS(msg, "constraints");
  EXPECT_HAS(msg, "time");

  msg = validate_error("unknown2.yaml", "scene:\n  mesh:\n    foo: 1\n");
  EXPECT_EQ(msg,
            "scene.mesh.foo: unknown key (expected one of: generator, size, cells, top_size, "
            "z_grading, x_grading, y_grading, file, tire, pattern)");

  msg = validate_error("unknown3.yaml",
                       "scene:\n  constraints:\n"
                       "    top_plate: {nodes: top, type: rigid_plate, foo: 1}\n");
  EXPECT_STARTS(msg, "scene.constraints.top_plate.foo: unknown key (expected one of: nodes, type");
  EXPECT_HAS(msg, "amplitude");

  msg = validate_error("unknown4.yaml",
                       "scene:\n  constraints:\n    top_plate:\n      nodes: top\n"
                       "      type: rigid_plate\n      amplitude: {type: ramp, finish: 1}\n");
  EXPECT_EQ(msg,
            "scene.constraints.top_plate.amplitude.finish: unknown key (expected one of: type, "
            "start, end, frequency, times, values)");
}

TEST(Validate, WrongTypes) {
  EXPECT_EQ(validate_error("t1.yaml", "scene:\n  material:\n    density: abc\n"),
            "scene.material.density: must be a number (got 'abc')");
  EXPECT_EQ(validate_error("t2.yaml", "scene:\n  title: 12\n"),
            "scene.title: must be a string (got 12)");
  EXPECT_EQ(validate_error("t3.yaml", "scene:\n  material:\n    density: [1, 2]\n"),
            "scene.material.density: must be a number (got [1,2])");
  EXPECT_EQ(validate_error("t4.yaml", "scene:\n  material:\n    density: true\n"),
            "scene.material.density: must be a number (got true)");
  EXPECT_EQ(validate_error("t5.yaml", "scene:\n  thermal:\n    enabled: 1\n"),
            "scene.thermal.enabled: must be true or false (got 1)");
  EXPECT_EQ(validate_error("t6.yaml", "scene:\n  title: [a, b]\n"),
            "scene.title: must be a string (got [\"a\",\"b\"])");
  EXPECT_EQ(validate_error("t7.yaml", "scene:\n  title: {a: 1}\n"),
            "scene.title: must be a string (got a map)");
  EXPECT_EQ(validate_error("t8.yaml", "scene:\n  mesh: 5\n"), "scene.mesh: must be a map (got 5)");
  EXPECT_EQ(validate_error("t9.yaml", "scene:\n  constraints: 5\n"),
            "scene.constraints: must be a map of named entries (got 5)");
  EXPECT_EQ(validate_error("t10.yaml", "scene:\n  constraints:\n    c: 5\n"),
            "scene.constraints.c: must be a map (got 5)");
  EXPECT_EQ(validate_error("t11.yaml", "scene:\n  mesh: {size: 1}\n"),
            "scene.mesh.size: must be a list of numbers (got 1)");
  EXPECT_EQ(validate_error("t12.yaml", "scene:\n  mesh: {size: [a, b, c]}\n"),
            "scene.mesh.size: must be a list of numbers (got [\"a\",\"b\",\"c\"])");
  EXPECT_EQ(validate_error("t13.yaml", "scene:\n  mesh: {cells: [1.5, 1, 1]}\n"),
            "scene.mesh.cells: must be a list of integers (got [1.5,1,1])");
  EXPECT_EQ(validate_error("t14.yaml", "scene:\n  time: {max_steps: 1.5}\n"),
            "scene.time.max_steps: must be an integer (got 1.5)");
  EXPECT_EQ(validate_error("t15.yaml", "scene:\n  mesh: {generator: [box]}\n"),
            "scene.mesh.generator: must be a string (got [\"box\"])");
  EXPECT_EQ(validate_error("t16.yaml",
                           "scene:\n  constraints:\n"
                           "    c: {nodes: top, type: rigid_plate, fixed: {x: 1}}\n"),
            "scene.constraints.c.fixed: must be a list of names (got a map)");
}

TEST(Validate, IntegersAreAcceptedForReals) {
  const std::string path = write_file(
      "ints_for_reals.yaml", "scene:\n  mesh: {size: [1, 1, 1]}\n  material: {density: 1000}\n");
  const Json r = grip::resolve_scene(grip::read_scene_file(path));
  const Json& size = r.at("mesh").at("size");
  ASSERT_EQ(size.size(), 3u);
  for (const auto& v : size) {
    EXPECT_TRUE(v.is_number_float()) << size.dump();
    EXPECT_EQ(v.get<double>(), 1.0);
  }
  EXPECT_TRUE(r.at("material").at("density").is_number_float());
  EXPECT_EQ(r.at("material").at("density").get<double>(), 1000.0);
}

TEST(Validate, OutOfRange) {
  EXPECT_EQ(validate_error("r1.yaml", "scene:\n  material:\n    density: -1\n"),
            "scene.material.density: must be > 0 (got -1)");
  EXPECT_EQ(validate_error("r2.yaml", "scene:\n  time:\n    dt_safety: 0\n"),
            "scene.time.dt_safety: must be in (0, 1] (got 0)");
  EXPECT_EQ(validate_error("r3.yaml", "scene:\n  time:\n    dt_safety: 1.5\n"),
            "scene.time.dt_safety: must be in (0, 1] (got 1.5)");
  EXPECT_EQ(validate_error("r4.yaml", "scene:\n  time:\n    dt_safety: 1.0\n"), "<no error>");
  EXPECT_EQ(validate_error("r5.yaml", "scene:\n  material:\n    nu: 0.5\n"),
            "scene.material.nu: must be in (-1, 0.5) (got 0.5)");
  EXPECT_EQ(validate_error("r6.yaml", "scene:\n  material:\n    nu: 0.49\n"), "<no error>");
  EXPECT_EQ(validate_error("r7.yaml", "scene:\n  damping:\n    mass_proportional: -1\n"),
            "scene.damping.mass_proportional: must be >= 0 (got -1)");
  EXPECT_EQ(validate_error("r8.yaml", "scene:\n  element:\n    hourglass_stiffness: 2\n"),
            "scene.element.hourglass_stiffness: must be in [0, 1] (got 2)");
  // list entries are checked one by one and named by index
  EXPECT_EQ(validate_error("r9.yaml", "scene:\n  mesh: {size: [1, 1, 0]}\n"),
            "scene.mesh.size[2]: must be > 0 (got 0)");
  EXPECT_EQ(validate_error("r10.yaml", "scene:\n  mesh: {cells: [0, 1, 1]}\n"),
            "scene.mesh.cells[0]: must be in [1, 10000000] (got 0)");
  // an integer key
  EXPECT_EQ(validate_error("r11.yaml", "scene:\n  time: {max_steps: -1}\n"),
            "scene.time.max_steps: must be in [0, 1000000000000000] (got -1)");
}

TEST(Validate, NonFiniteNumbers) {
  // YAML's .inf and .nan are numbers (YAML 1.2 core schema), and so are inf and nan in --set
  EXPECT_EQ(validate_error("inf.yaml", "scene:\n  time: {end: .inf}\n"),
            "scene.time.end: must be finite (got inf)");
  EXPECT_EQ(validate_error("nan.yaml", "scene:\n  time: {end: .nan}\n"),
            "scene.time.end: must be finite (got nan)");
  EXPECT_EQ(set_error("scene.time.end=inf"), "scene.time.end: must be finite (got inf)");
  EXPECT_EQ(set_error("scene.time.end=nan"), "scene.time.end: must be finite (got nan)");
}

TEST(Validate, EnumNamesTheChoices) {
  EXPECT_EQ(validate_error("e1.yaml", "scene:\n  mesh:\n    generator: sphere\n"),
            "scene.mesh.generator: must be one of box | tapered_block | gmsh | tire (got "
            "'sphere')");
  EXPECT_EQ(validate_error("e2.yaml",
                           "scene:\n  constraints:\n"
                           "    c: {nodes: top, type: rigid_plate, fixed: [x, w]}\n"),
            "scene.constraints.c.fixed[1]: must be one of x | y | z (got 'w')");
  EXPECT_EQ(validate_error("e3.yaml", "scene:\n  constraints:\n    c: {nodes: top, type: glue}\n"),
            "scene.constraints.c.type: must be one of displacement | velocity | rigid_plate "
            "(got 'glue')");
}

TEST(Validate, ListSize) {
  EXPECT_EQ(validate_error("l1.yaml", "scene:\n  mesh:\n    cells: [8, 8]\n"),
            "scene.mesh.cells: must be a list of 3 integers (got 2 entries: [8,8])");
  EXPECT_EQ(validate_error("l2.yaml", "scene:\n  mesh:\n    size: [1, 1, 1, 1]\n"),
            "scene.mesh.size: must be a list of 3 numbers (got 4 entries: [1,1,1,1])");
}

TEST(Validate, SingleNameIsAListOfOne) {
  const std::string path =
      write_file("fixed_one.yaml",
                 "scene:\n  constraints:\n    c: {nodes: top, type: rigid_plate, fixed: x}\n");
  const Json r = grip::resolve_scene(grip::read_scene_file(path));
  EXPECT_EQ(r.at("constraints").at("c").at("fixed"), Json::array({"x"}));
}

TEST(Validate, MissingRequiredKeys) {
  EXPECT_EQ(validate_error("m1.yaml", "scene:\n  constraints:\n    c: {type: rigid_plate}\n"),
            "scene.constraints.c.nodes: required key is missing (Node set (generators: bottom "
            "top xmin xmax ymin ymax sides).)");
  EXPECT_EQ(validate_error("m2.yaml", "scene:\n  constraints:\n    c: {nodes: top}\n"),
            "scene.constraints.c.type: required key is missing (Kind of constraint.)");
  EXPECT_EQ(validate_error("m3.yaml", "scene:\n  loads:\n    l: {surface: top}\n"),
            "scene.loads.l.value: required key is missing (Pressure times the amplitude.)");
  EXPECT_EQ(validate_error("m4.yaml", "scene:\n  loads:\n    l: {value: 1}\n"),
            "scene.loads.l.surface: required key is missing (Surface (generators: bottom top "
            "xmin xmax ymin ymax sides).)");
  // an optional map, once given, checks its own required keys
  EXPECT_EQ(validate_error("m5.yaml", "scene:\n  contact: {}\n"),
            "scene.contact.master: required key is missing (Name of the rigid surface (a key of "
            "scene.rigid_surfaces).)");
  EXPECT_EQ(validate_error("m6.yaml", "scene:\n  rigid_surfaces:\n    road: {radius: 1}\n"),
            "scene.rigid_surfaces.road.type: required key is missing (Surface kind.)");
}

TEST(Validate, DefaultsAreFilledIn) {
  const std::string path = write_file("almost_empty.yaml", "scene:\n  title: defaults\n");
  const Json r = grip::resolve_scene(grip::read_scene_file(path));
  EXPECT_EQ(r.at("title"), "defaults");
  EXPECT_EQ(r.at("mesh").at("generator"), "box");
  EXPECT_EQ(r.at("mesh").at("cells"), Json::array({8, 8, 4}));
  EXPECT_EQ(r.at("element").at("formulation"), "one_point_fbar");
  EXPECT_EQ(r.at("material").at("model"), "neo_hookean");
  EXPECT_DOUBLE_EQ(r.at("time").at("dt_safety").get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(r.at("time").at("end").get<double>(), 0.01);
  EXPECT_EQ(r.at("output").at("directory"), "out");
  EXPECT_EQ(r.at("constraints"), Json::object());
  EXPECT_EQ(r.at("thermal").at("enabled"), false);
  EXPECT_EQ(r.at("thermal").at("cvode").at("linear_solver"), "klu");
  // optional physics stays absent, optional leaves without default too
  EXPECT_FALSE(r.contains("contact"));
  EXPECT_FALSE(r.at("material").contains("E"));
  EXPECT_FALSE(r.at("mesh").contains("top_size"));
  // a scene with nothing under `scene` resolves to the same defaults
  const std::string bare = write_file("bare.yaml", "scene:\n");
  Json rb = grip::resolve_scene(grip::read_scene_file(bare));
  rb["title"] = "defaults";
  EXPECT_EQ(rb, r);
  // entries of collections get their defaults too
  const std::string c = write_file(
      "entry_defaults.yaml", "scene:\n  constraints:\n    c: {nodes: top, type: rigid_plate}\n");
  const Json rc = grip::resolve_scene(grip::read_scene_file(c));
  EXPECT_EQ(rc.at("constraints").at("c").at("amplitude").at("type"), "constant");
  EXPECT_EQ(rc.at("constraints").at("c").at("force"), Json::array({0.0, 0.0, 0.0}));
  EXPECT_FALSE(rc.at("constraints").at("c").contains("component"));
}

TEST(Validate, ExampleSceneResolvesAndIsAFixedPoint) {
  const Json scene = grip::read_scene_file(example_path());
  Json r;
  ASSERT_EQ(error_of([&] { r = grip::resolve_scene(scene); }), "<no error>");
  EXPECT_EQ(r.at("constraints").at("top_plate").at("type"), "rigid_plate");
  EXPECT_EQ(r.at("constraints").at("top_plate").at("fixed"), Json::array({"x", "y"}));
  EXPECT_DOUBLE_EQ(r.at("constraints").at("top_plate").at("force")[2].get<double>(), -120.0);
  EXPECT_DOUBLE_EQ(r.at("time").at("end").get<double>(), 0.004);
  // the resolved scene (what summary.json stores) validates to itself
  EXPECT_EQ(grip::resolve_scene(r), r);
}

// ---------------------------------------------------------------------------------------------
// --set

TEST(Override, ParsesNumbersStringsBooleansAndLists) {
  Json s = Json::object();
  grip::apply_override(s, "scene.mesh.cells=[12,6,16]");
  EXPECT_EQ(s.at("mesh").at("cells"), Json::array({12, 6, 16}));
  for (const auto& v : s.at("mesh").at("cells")) EXPECT_TRUE(v.is_number_integer());

  grip::apply_override(s, "scene.mesh.size=[0.1, 0, 1]");
  const Json& size = s.at("mesh").at("size");
  ASSERT_EQ(size.size(), 3u);
  for (const auto& v : size) EXPECT_TRUE(v.is_number_float()) << size.dump();
  EXPECT_EQ(size, Json::array({0.1, 0.0, 1.0}));

  grip::apply_override(s, "scene.time.end=5e-4");
  EXPECT_TRUE(s.at("time").at("end").is_number_float());
  EXPECT_EQ(s.at("time").at("end").get<double>(), 5e-4);
  grip::apply_override(s, "scene.time.max_steps=100");
  EXPECT_TRUE(s.at("time").at("max_steps").is_number_integer());
  EXPECT_EQ(s.at("time").at("max_steps"), 100);
  grip::apply_override(s, "scene.title=hello world");
  EXPECT_EQ(s.at("title"), "hello world");
  grip::apply_override(s, "scene.output.directory='12'");  // quotes keep a number a string
  EXPECT_EQ(s.at("output").at("directory"), "12");
  grip::apply_override(s, "scene.thermal.enabled=true");
  EXPECT_EQ(s.at("thermal").at("enabled"), true);
  grip::apply_override(s, "scene.thermal.enabled=False");
  EXPECT_EQ(s.at("thermal").at("enabled"), false);
  grip::apply_override(s, "scene.contact.slave=[bottom, sides]");
  EXPECT_EQ(s.at("contact").at("slave"), Json::array({"bottom", "sides"}));
  grip::apply_override(s, "scene.title=a=b");  // the first '=' splits
  EXPECT_EQ(s.at("title"), "a=b");
  grip::apply_override(s, " scene.time.end = 0.25 ");
  EXPECT_EQ(s.at("time").at("end").get<double>(), 0.25);

  EXPECT_EQ(grip::parse_value("[]"), Json::array());
  EXPECT_EQ(grip::parse_value("-3"), -3);
  EXPECT_EQ(grip::parse_value("\"x y\""), "x y");
}

// Requirement: a --set value is typed as the same text in a scene file (the YAML 1.2 core
// schema): TRUE/FALSE, .nan and ~ as in a file, nested lists as lists; a text that YAML would
// read as a map or a comment stays the text as written; a duplicate key in a --set map names
// its full key path.
TEST(Override, TypesValuesAsTheSceneFileDoes) {
  Json s = Json::object();
  grip::apply_override(s, "scene.output.exact_times=TRUE");
  EXPECT_EQ(s.at("output").at("exact_times"), true);
  grip::apply_override(s, "scene.output.exact_times=FALSE");
  EXPECT_EQ(s.at("output").at("exact_times"), false);
  grip::apply_override(s, "scene.time.end=.nan");
  ASSERT_TRUE(s.at("time").at("end").is_number_float());
  EXPECT_TRUE(std::isnan(s.at("time").at("end").get<double>()));
  grip::apply_override(s, "scene.time.end=~");
  EXPECT_TRUE(s.at("time").at("end").is_null());
  grip::apply_override(s, "scene.mesh.cells=[[3,3,2]]");
  EXPECT_EQ(s.at("mesh").at("cells"), Json::parse("[[3,3,2]]"));
  grip::apply_override(s, "scene.title=Block: sliding");
  EXPECT_EQ(s.at("title"), "Block: sliding");
  grip::apply_override(s, "scene.title=Run #3");
  EXPECT_EQ(s.at("title"), "Run #3");
  try {
    grip::apply_override(s, "scene.time={end: 1e-4, end: 2e-4}");
    ADD_FAILURE() << "no error";
  } catch (const grip::InputError& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.rfind("--set scene.time:", 0), 0u) << w;
    EXPECT_NE(w.find("scene.time.end: duplicate key"), std::string::npos) << w;
  }
  // the same validation as the file: a NaN from --set is refused by the schema
  Json f = grip::read_scene_file(example_path());
  grip::apply_override(f, "scene.time.end=.nan");
  try {
    grip::resolve_scene(f);
    ADD_FAILURE() << "no error";
  } catch (const grip::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.time.end"), std::string::npos) << e.what();
  }
}

// Requirement: a value in braces is a YAML flow map, typed as in a scene file (integers,
// reals, strings, nested lists), and replaces the whole map at its key; a malformed map is an
// InputError naming the --set key.
TEST(Override, ParsesFlowMaps) {
  Json s = Json::object();
  grip::apply_override(s, "scene.materials.apex={model: neo_hookean, density: 1200, C10: 5.0e6}");
  const Json& m = s.at("materials").at("apex");
  EXPECT_EQ(m.at("model"), "neo_hookean");
  EXPECT_TRUE(m.at("density").is_number_integer());
  EXPECT_EQ(m.at("density"), 1200);
  EXPECT_TRUE(m.at("C10").is_number_float());
  EXPECT_EQ(m.at("C10").get<double>(), 5.0e6);
  grip::apply_override(s, "scene.materials.apex={model: mooney_rivlin, cells: [1, 2]}");
  EXPECT_EQ(s.at("materials").at("apex").size(), 2u);  // replaced, not merged
  EXPECT_EQ(s.at("materials").at("apex").at("cells"), Json::array({1, 2}));
  try {
    grip::apply_override(s, "scene.parts.apex={elements: bead_apex");
    ADD_FAILURE() << "no error";
  } catch (const grip::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set scene.parts.apex: malformed map", 0), 0u)
        << e.what();
  }
}

TEST(Override, ReplacesAValueOfTheFile) {
  Json s = grip::read_scene_file(example_path());
  grip::apply_override(s, "scene.time.end=0.0005");
  grip::apply_override(s, "scene.constraints.top_plate.amplitude.end=0.001");
  const Json r = grip::resolve_scene(s);
  EXPECT_EQ(r.at("time").at("end").get<double>(), 0.0005);
  EXPECT_EQ(r.at("constraints").at("top_plate").at("amplitude").at("end").get<double>(), 0.001);
  EXPECT_EQ(r.at("constraints").at("top_plate").at("amplitude").at("type"), "smooth_step");
}

TEST(Override, Errors) {
  Json s = grip::read_scene_file(example_path());
  auto set = [&](const std::string& a) { return error_of([&] { grip::apply_override(s, a); }); };
  EXPECT_EQ(set("scene.time.end"),
            "--set scene.time.end: expected KEY=VALUE, e.g. scene.mesh.cells=[16,16,8]");
  EXPECT_EQ(set("=3"), "--set =3: expected KEY=VALUE, e.g. scene.mesh.cells=[16,16,8]");
  EXPECT_EQ(set("time.end=3"), "--set time.end: keys start with 'scene.' (e.g. scene.time.end)");
  EXPECT_EQ(set("scene=3"), "--set scene: keys start with 'scene.' (e.g. scene.time.end)");
  EXPECT_EQ(set("scene.title.x=1"), "--set scene.title.x: scene.title is a value, not a map");
  EXPECT_EQ(set("scene.time.end.x.y=1"),
            "--set scene.time.end.x.y: scene.time.end is a value, not a map");
  EXPECT_EQ(set("scene..x=1"), "--set scene..x: empty key component");
  EXPECT_EQ(set("scene.=1"), "--set scene.: empty key component");
  EXPECT_EQ(set("scene.mesh.cells=[1,2"),
            "--set scene.mesh.cells: malformed list '[1,2': missing ']'");
}

TEST(Override, ValuesGoThroughTheSameValidation) {
  EXPECT_EQ(set_error("scene.time.dt_safety=2"), "scene.time.dt_safety: must be in (0, 1] (got 2)");
  EXPECT_EQ(set_error("scene.time.dt_safety=1"), "<no error>");
  EXPECT_EQ(set_error("scene.mesh.size=[0.1, 0, 1]"), "scene.mesh.size[1]: must be > 0 (got 0)");
  EXPECT_EQ(set_error("scene.mesh.cells=[12,6,16]"), "<no error>");
  EXPECT_EQ(set_error("scene.mesh.cells=[12,6]"),
            "scene.mesh.cells: must be a list of 3 integers (got 2 entries: [12,6])");
  EXPECT_EQ(set_error("scene.mesh.size=[]"), "scene.mesh.size: must be a list of numbers (got [])");
  EXPECT_EQ(set_error("scene.mesh.cells=[1,,2]"),
            "scene.mesh.cells: must be a list of integers (got [1,null,2])");
  EXPECT_EQ(set_error("scene.title=12"), "scene.title: must be a string (got 12)");
  EXPECT_EQ(set_error("scene.thermal.enabled=yes"),
            "scene.thermal.enabled: must be true or false (got 'yes')");
  EXPECT_EQ(set_error("scene.mesh=3"), "scene.mesh: must be a map (got 3)");
  EXPECT_STARTS(set_error("scene.foo.bar=1"), "scene.foo: unknown key (expected one of: title");
  EXPECT_EQ(set_error("scene.constraints.new.nodes=top"),
            "scene.constraints.new.type: required key is missing (Kind of constraint.)");
}

TEST(Describe, ShortTextsOfValues) {
  EXPECT_EQ(grip::describe(Json("x")), "'x'");
  EXPECT_EQ(grip::describe(Json::object()), "a map");
  EXPECT_EQ(grip::describe(Json()), "nothing");
  EXPECT_EQ(grip::describe(Json::array({1, 2})), "[1,2]");
  EXPECT_EQ(grip::describe(Json(1.5)), "1.5");
}

// ---------------------------------------------------------------------------------------------
// References checked while assembling (run_scene)

TEST(Assemble, SmallSceneRuns) {
  // the valid counterpart of every scene below
  EXPECT_EQ(run_error("assemble_ok.yaml", small_scene()), "<no error>");
}

TEST(Assemble, UnknownNodeSetNamesSetAndPath) {
  const std::string msg = run_error(
      "unknown_set.yaml",
      small_scene("", "", "    base: {nodes: floor, type: displacement, component: all}\n"));
  EXPECT_EQ(
      msg,
      "scene.constraints.base.nodes: unknown node set 'floor' (the mesh has: all, bottom, sides, "
      "top, xmax, xmin, ymax, ymin)");
  // a rigid plate's node set is checked too
  const std::string msg3 =
      run_error("unknown_set3.yaml",
                small_scene("", "",
                            "    base: {nodes: bottom, type: displacement, component: all}\n"
                            "    plate: {nodes: lid, type: rigid_plate}\n"));
  EXPECT_STARTS(msg3, "scene.constraints.plate.nodes: unknown node set 'lid' (the mesh has: ");
}

TEST(Assemble, UnknownSurfaceInALoad) {
  const std::string ok = run_error(
      "surface_ok.yaml",
      small_scene("", "", "    base: {nodes: bottom, type: displacement, component: all}\n",
                  "  loads:\n    p: {surface: top, value: 1000}\n"));
  EXPECT_EQ(ok, "<no error>");
  const std::string msg = run_error(
      "surface_bad.yaml",
      small_scene("", "", "    base: {nodes: bottom, type: displacement, component: all}\n",
                  "  loads:\n    p: {surface: roof, value: 1000}\n"));
  EXPECT_EQ(msg,
            "scene.loads.p.surface: unknown surface 'roof' (the mesh has: bottom, sides, top, "
            "xmax, xmin, ymax, ymin)");
}

TEST(Assemble, DisplacementAndVelocityNeedAComponent) {
  EXPECT_EQ(run_error("no_component.yaml",
                      small_scene("", "", "    base: {nodes: bottom, type: displacement}\n")),
            "scene.constraints.base.component: required for type displacement (x, y, z or all)");
  EXPECT_EQ(run_error("no_component_v.yaml",
                      small_scene("", "",
                                  "    base: {nodes: bottom, type: displacement, component: all}\n"
                                  "    push: {nodes: top, type: velocity, value: -0.1}\n")),
            "scene.constraints.push.component: required for type velocity (x, y, z or all)");
}

TEST(Assemble, AmplitudeEndMustFollowStart) {
  const std::string base = "    base: {nodes: bottom, type: displacement, component: all}\n";
  EXPECT_EQ(run_error("amp_ok.yaml",
                      small_scene(
                          "", "",
                          base + "    push: {nodes: top, type: displacement, component: z, "
                                 "value: -1e-6, amplitude: {type: ramp, start: 0, end: 1e-5}}\n")),
            "<no error>");
  EXPECT_EQ(
      run_error(
          "amp_equal.yaml",
          small_scene("", "",
                      base + "    push: {nodes: top, type: displacement, component: z, "
                             "value: -1e-6, amplitude: {type: ramp, start: 1e-3, end: 1e-3}}\n")),
      "scene.constraints.push.amplitude.end: must be > start (0.001) for a ramp amplitude "
      "(got 0.001)");
  // the default end (0) is before any positive start
  EXPECT_EQ(run_error("amp_default_end.yaml",
                      small_scene("", "",
                                  base + "    push: {nodes: top, type: velocity, component: z, "
                                         "amplitude: {type: smooth_step, start: 1e-3}}\n")),
            "scene.constraints.push.amplitude.end: must be > start (0.001) for a smooth_step "
            "amplitude (got 0)");
  // example scene with --set, on a rigid plate and on a load
  EXPECT_EQ(run_error("amp_plate.yaml",
                      small_scene("", "", base + "    plate: {nodes: top, type: rigid_plate}\n"),
                      {"scene.constraints.plate.amplitude.type=smooth_step",
                       "scene.constraints.plate.amplitude.start=0.002",
                       "scene.constraints.plate.amplitude.end=0.001"}),
            "scene.constraints.plate.amplitude.end: must be > start (0.002) for a smooth_step "
            "amplitude (got 0.001)");
  EXPECT_EQ(run_error("amp_load.yaml",
                      small_scene("", "", base,
                                  "  loads:\n    p: {surface: top, value: 1000, amplitude: {type: "
                                  "ramp}}\n")),
            "scene.loads.p.amplitude.end: must be > start (0) for a ramp amplitude (got 0)");
  // a constant amplitude ignores start and end
  EXPECT_EQ(run_error("amp_constant.yaml",
                      small_scene("", "", base,
                                  "  loads:\n    p: {surface: top, value: 1000, amplitude: {type: "
                                  "constant, start: 1}}\n")),
            "<no error>");
}

TEST(Assemble, MeshGeneratorRequirements) {
  EXPECT_EQ(run_error("tapered_ok.yaml",
                      small_scene("    generator: tapered_block\n    top_size: [0.008, 0.008]\n")),
            "<no error>");
  EXPECT_EQ(run_error("tapered_no_top.yaml", small_scene("    generator: tapered_block\n")),
            "scene.mesh.top_size: required for generator tapered_block");
  EXPECT_EQ(run_error("gmsh_no_file.yaml", small_scene("    generator: gmsh\n")),
            "scene.mesh.file: required for generator gmsh");
  // a relative file is found next to the scene file, and named in the message
  fs::remove(tmp_dir() / "no_such_mesh.msh");
  EXPECT_EQ(
      run_error("gmsh_missing.yaml",
                small_scene("    generator: gmsh\n    file: no_such_mesh.msh\n")),
      "scene.mesh.file: cannot open mesh file '" + (tmp_dir() / "no_such_mesh.msh").string() + "'");
}

TEST(Assemble, LinearElasticNeedsEAndNu) {
  EXPECT_EQ(run_error("le_ok.yaml",
                      small_scene("", "    model: linear_elastic\n    E: 1.0e6\n    nu: 0.3\n")),
            "<no error>");
  EXPECT_EQ(run_error("le_no_E.yaml", small_scene("", "    model: linear_elastic\n    nu: 0.3\n")),
            "scene.material.E: required for model linear_elastic");
  EXPECT_EQ(
      run_error("le_no_nu.yaml", small_scene("", "    model: linear_elastic\n    E: 1.0e6\n")),
      "scene.material.nu: required for model linear_elastic");
}

// The thermal model is heated by friction: asking for it without a contact block is an input
// error naming the key.
TEST(Assemble, ThermalNeedsContact) {
  const std::string base = "    base: {nodes: bottom, type: displacement, component: all}\n";
  EXPECT_EQ(run_error("thermal.yaml", small_scene("", "", base, "  thermal: {enabled: true}\n")),
            "scene.thermal.enabled: the thermal model is heated by friction and needs a contact "
            "block (scene.contact)");
}

// ---------------------------------------------------------------------------------------------
// The reference (grip schema, docs/input.md)

// Every key path of the schema, with its parent section ("scene.mesh" for scene.mesh.size) and
// whether it is a leaf (a table row) or a map (a section of its own).
struct KeyRef {
  std::string section, key, path;
  bool leaf;
};
void walk(const grip::SchemaNode& n, const std::string& path, std::vector<KeyRef>& out) {
  using K = grip::SchemaNode::Kind;
  if (n.kind == K::Collection) {
    walk(*n.entry, path + ".<name>", out);
    return;
  }
  for (const auto& [key, c] : n.children) {
    const bool leaf = c.kind != K::Map && c.kind != K::Collection;
    out.push_back({path, key, path + "." + key, leaf});
    if (!leaf) walk(c, path + "." + key, out);
  }
}

// The sections of the Markdown reference: "### `path`" headings, each with its text.
std::map<std::string, std::string> sections(const std::string& md) {
  std::map<std::string, std::string> out;
  std::istringstream in(md);
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.rfind("### `", 0) == 0 && line.size() > 6 && line.back() == '`') {
      current = line.substr(5, line.size() - 6);
      out[current];
    } else if (!current.empty()) {
      out[current] += line + "\n";
    }
  }
  return out;
}

TEST(SchemaMarkdown, MentionsEveryKey) {
  const std::string md = grip::schema_markdown(grip::scene_schema(), "scene");
  const auto sec = sections(md);
  std::vector<KeyRef> keys;
  walk(grip::scene_schema(), "scene", keys);
  ASSERT_GT(keys.size(), 100u);  // the walk found the schema
  for (const auto& k : keys) {
    if (k.leaf) {
      auto it = sec.find(k.section);
      ASSERT_NE(it, sec.end()) << "no section `" << k.section << "` for " << k.path;
      EXPECT_HAS(it->second, "| `" + k.key + "` |");
    } else {
      EXPECT_TRUE(sec.count(k.path)) << "no section `" << k.path << "`";
    }
  }
  // and a few rows in full: type, default, range, unit
  EXPECT_HAS(sec.at("scene.material"), "| `density` | a number | `1100.0` | > 0 | kg/m^3 |");
  EXPECT_HAS(sec.at("scene.time"), "| `dt_safety` | a number | `0.9` | in (0, 1] |");
  EXPECT_HAS(sec.at("scene.constraints.<name>"), "| `nodes` | a string | required |");
  EXPECT_HAS(sec.at("scene.mesh"), "box \\| tapered_block \\| gmsh");
}

TEST(SchemaMarkdown, DocsInputMdIsUpToDate) {
  const fs::path doc = fs::path(GRIP_SOURCE_DIR) / "docs" / "input.md";
  if (!fs::exists(doc)) GTEST_SKIP() << doc << " does not exist (make docs generates it)";
  std::ifstream in(doc);
  std::stringstream text;
  text << in.rdbuf();
  const std::string expected = grip::schema_markdown(grip::scene_schema(), "scene");
  if (text.str() == expected) return;
  // name the first line that differs rather than printing both files
  std::istringstream a(text.str()), b(expected);
  std::string la, lb;
  int line = 1;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(a, la)),
               gb = static_cast<bool>(std::getline(b, lb));
    if (!ga || !gb || la != lb) {
      ADD_FAILURE() << doc << " differs from `grip schema` (regenerate it with `make docs`); "
                    << "first difference at line " << line
                    << ":\n  docs/input.md: " << (ga ? la : "<end of file>")
                    << "\n  grip schema:   " << (gb ? lb : "<end of text>");
      return;
    }
    ++line;
  }
}

}  // namespace

namespace {

// Computed numbers in messages are formatted: 150 K - 293.15 K is -143.15 K, not
// -143.14999999999998 K.
TEST(Assemble, ComputedNumbersInMessagesAreFormatted) {
  const std::string msg = run_error(
      "wlf_pole.yaml",
      small_scene("", "", "    base: {nodes: top, type: displacement, component: all}\n",
                  "  rigid_surfaces: {road: {type: plane}}\n"
                  "  contact: {slave: [bottom], master: road, friction: {rate_temperature: "
                  "{model: wlf_savkoor}}}\n"
                  "  thermal: {initial_temperature: 150.0}\n"));
  EXPECT_EQ(msg,
            "scene.thermal.initial_temperature: T - T_ref = -143.15 K is at or below the WLF "
            "pole -C2 = -101.6 K (scene.contact.friction.rate_temperature)");
  EXPECT_EQ(grip::num(150.0 - 293.15), "-143.15");
  EXPECT_EQ(grip::num(1e-4), "0.0001");
  EXPECT_EQ(grip::num(3.0e7), "30000000");
}

}  // namespace
