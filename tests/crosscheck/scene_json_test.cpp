// SPDX-License-Identifier: MIT
// `crosscheck scene S --json` (docs/solver-protocol.md): every suite scene's JSON parses and holds exactly the loaded
// scene (numbers read back bit for bit), the keys of docs/solver-protocol.md in its order, resolved materials and
// inertias, byte-stable output, string escaping, the doc's Python snippet, and the JSON writer's numbers and
// strings. Its bad inputs are rows of docs/bad-inputs.md (BadInput.*).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/engine/rigid_world.h"
#include "core/rigid2d/polygon.h"
#include "crosscheck/scene/json_writer.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/scene_json.h"
#include "crosscheck/scene/suite.h"
#include "shell.h"

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;
using pba::Body;
using pba::Scene;
using pba::crosscheck::jsonNumber;
using pba::crosscheck::jsonString;
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::slurp;

const fs::path kProtocolDoc = fs::path(PBA_SOURCE_DIR) / "docs" / "solver-protocol.md";

// `crosscheck scene <target> <options>` run in `dir`.
Result sceneCommand(const fs::path& dir, const std::string& target, const std::string& options = "--json") {
  return pba::testing::shell(dir, "'" PBA_CROSSCHECK_EXE "' scene '" + target + "' " + options);
}

Scene loadScene(const std::string& target) {
  return pba::crosscheck::loadSuite({target}, PBA_SCENES_DIR).front().scene;
}

// The text `crosscheck scene <target> --json` prints (it must succeed, silently on stderr).
std::string sceneText(const std::string& target) {
  const Result r = sceneCommand(freshDir("scene_json"), target);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return r.out;
}

// Parsed by nlohmann, which is strict RFC 8259: it refuses trailing commas, comments, NaN, a bare word.
json sceneJson(const std::string& target) { return json::parse(sceneText(target)); }

void expectVec(const json& j, const pba::Vec3& v, const std::string& what) {
  ASSERT_EQ(j.size(), 3u) << what;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(j[k].get<double>(), v[k]) << what << "[" << k << "]";
}

// Every number of a body reads back as the double the loader produced (shortest round-trip printing).
void expectBody(const json& j, const Scene& s, std::size_t i) {
  const Body& b = s.bodies[i];
  const std::string what = s.name + " body " + b.name;
  EXPECT_EQ(j.at("index").get<std::size_t>(), i) << what;
  EXPECT_EQ(j.at("name").get<std::string>(), b.name) << what;
  EXPECT_EQ(j.at("shape").get<std::string>(), pba::crosscheck::shapeKeyword(b.shape)) << what;
  EXPECT_EQ(j.at("mass").get<double>(), b.mass) << what;
  expectVec(j.at("position"), b.position, what + " position");
  expectVec(j.at("velocity"), b.velocity, what + " velocity");
  EXPECT_EQ(j.at("damping").get<double>(), s.dampingOf(i)) << what;
  if (!pba::isRigid2D(b)) {
    EXPECT_EQ(j.at("radius").get<double>(), b.radius) << what;
    EXPECT_FALSE(j.contains("inertia") || j.contains("angle") || j.contains("vertices")) << what;
    return;
  }
  EXPECT_EQ(j.at("inertia").get<double>(), pba::RigidWorld::inertiaAboutG(b)) << what;
  EXPECT_EQ(j.at("angle").get<double>(), b.angle) << what;
  EXPECT_EQ(j.at("angular_velocity").get<double>(), b.angularVelocity) << what;
  const std::vector<pba::Vec2> outline = pba::outline(b);
  ASSERT_EQ(j.at("vertices").size(), outline.size()) << what;
  for (std::size_t k = 0; k < outline.size(); ++k) {
    EXPECT_EQ(j["vertices"][k][0].get<double>(), outline[k].x()) << what;
    EXPECT_EQ(j["vertices"][k][1].get<double>(), outline[k].y()) << what;
  }
}

// The pairs that can touch: body pairs without two particles, and every body with every static object.
std::size_t expectedContacts(const Scene& s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    for (std::size_t j = i + 1; j < s.bodies.size(); ++j)
      n += s.bodies[i].shape != pba::Shape::Particle || s.bodies[j].shape != pba::Shape::Particle;
  return n + s.bodies.size() * (s.planes.size() + s.staticSpheres.size() + s.triangles.size());
}

// Oracle: docs/solver-protocol.md: every suite scene's JSON is valid JSON and holds what the loader holds, every
// number bit for bit, with one entry per pair that can touch.
TEST(SceneJson, EverySuiteSceneParsesAndHoldsTheLoadedScene) {
  const std::vector<std::string> files = pba::crosscheck::suiteFiles(PBA_SCENES_DIR);
  ASSERT_GE(files.size(), 40u);
  for (const std::string& file : files) {
    const Scene s = pba::crosscheck::loadSceneFile(file).scene;
    const json j = sceneJson(file);
    EXPECT_EQ(j.at("schema_version").get<int>(), 1) << file;
    EXPECT_EQ(j.at("name").get<std::string>(), s.name);
    EXPECT_EQ(j.at("title").get<std::string>(), s.title) << file;
    EXPECT_EQ(j.at("dimension").get<int>(), s.dimension) << file;
    EXPECT_EQ(j.at("dt").get<double>(), s.timeStep) << file;
    EXPECT_EQ(j.at("step_count").get<int>(), s.stepCount) << file;
    EXPECT_EQ(j.at("duration").get<double>(), s.duration()) << file;
    EXPECT_EQ(j.at("sample_every").get<int>(), s.sampleEvery) << file;
    expectVec(j.at("gravity"), s.gravity, file + " gravity");
    EXPECT_EQ(j.at("solver").at("collision_passes").get<int>(), s.core.collisionPasses) << file;
    ASSERT_EQ(j.at("bodies").size(), s.bodies.size()) << file;
    for (std::size_t i = 0; i < s.bodies.size(); ++i) expectBody(j["bodies"][i], s, i);
    EXPECT_EQ(j.at("planes").size(), s.planes.size()) << file;
    EXPECT_EQ(j.at("static_spheres").size(), s.staticSpheres.size()) << file;
    EXPECT_EQ(j.at("triangles").size(), s.triangles.size()) << file;
    EXPECT_EQ(j.at("springs").size(), s.springs.size()) << file;
    EXPECT_EQ(j.at("attractions").size(), s.attractions.size()) << file;
    EXPECT_EQ(j.at("contacts").size(), expectedContacts(s)) << file;
  }
}

// The keys docs/solver-protocol.md documents, by section: "top" for "## The top level", "bodies[]" for
// "### `bodies[]`" and so on, each section's keys in the order of its table.
std::map<std::string, std::vector<std::string>> documentedKeys() {
  std::map<std::string, std::vector<std::string>> keys;
  std::ifstream doc(kProtocolDoc);
  std::string section;
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("## The top level", 0) == 0) section = "top";
    else if (line.rfind("#", 0) == 0 && line.find('`') != std::string::npos)
      section = line.substr(line.find('`') + 1, line.rfind('`') - line.find('`') - 1);
    else if (line.rfind("#", 0) == 0) section.clear();
    else if (!section.empty() && line.rfind("| `", 0) == 0)
      keys[section].push_back(line.substr(3, line.find('`', 3) - 3));
  }
  return keys;
}

// The keys of `object` are documented in `section`, in the documented order; `seen` collects them.
void expectDocumentedOrder(const ordered_json& object, const std::vector<std::string>& documented,
                           const std::string& section, std::map<std::string, int>& seen) {
  std::size_t at = 0;
  for (auto it = object.begin(); it != object.end(); ++it) {
    const auto found = std::find(documented.begin() + static_cast<std::ptrdiff_t>(at), documented.end(), it.key());
    ASSERT_NE(found, documented.end()) << section << ": key '" << it.key() << "' undocumented or out of order";
    at = static_cast<std::size_t>(found - documented.begin()) + 1;
    ++seen[section + "." + it.key()];
  }
}

// Oracle: docs/solver-protocol.md: the output's keys are the documented ones in the documented order (the top level
// exactly; other objects a subsequence, since a body has the keys of its shape), and each documented key is
// printed for some scene of a set that has every kind of object.
TEST(SceneJson, KeysAreTheDocumentedOnesInTheirOrder) {
  const std::map<std::string, std::vector<std::string>> doc = documentedKeys();
  ASSERT_EQ(doc.count("top"), 1u);
  std::map<std::string, int> seen;
  for (const std::string scene : {"bounce_e08", "polygon_drop", "point_force", "static_sphere", "triangle_ramp",
                                  "spring_damped", "spring_pair", "orbit", "free_fall", "box_drop_flat"}) {
    const ordered_json j = ordered_json::parse(sceneText(scene));
    std::vector<std::string> top;
    for (auto it = j.begin(); it != j.end(); ++it) top.push_back(it.key());
    EXPECT_EQ(top, doc.at("top")) << scene;
    for (const char* object : {"solver", "default_material"})
      expectDocumentedOrder(j.at(object), doc.at(object), object, seen);
    for (const char* list : {"bodies", "planes", "static_spheres", "triangles", "springs", "attractions", "contacts"})
      for (const ordered_json& item : j.at(list))
        expectDocumentedOrder(item, doc.at(std::string(list) + "[]"), list + std::string("[]"), seen);
    for (const ordered_json& body : j.at("bodies"))
      for (const ordered_json& f : body.value("point_forces", ordered_json::array()))
        expectDocumentedOrder(f, doc.at("point_forces[]"), "point_forces[]", seen);
  }
  for (const auto& [section, keys] : doc) {
    if (section == "top") continue;
    for (const std::string& k : keys) EXPECT_GT(seen[section + "." + k], 0) << section << "." << k << " never printed";
  }
}

// Oracle: bounce_e08.toml gives the pair (ball, ground) ε = 0.8, μ = 0; no [default_material]: ε = 1, μ = 0.
TEST(SceneJson, APairMaterialOfTheFile) {
  const json j = sceneJson("bounce_e08");
  EXPECT_EQ(j["default_material"], json::parse(R"({"restitution": 1.0, "friction": 0.0})"));
  ASSERT_EQ(j["contacts"].size(), 1u);
  EXPECT_EQ(j["contacts"][0], json::parse(R"({"body": "ball", "other": "ground", "other_kind": "plane",
                                               "restitution": 0.8, "friction": 0.0, "from": "materials"})"));
}

// Oracle: polygon_drop.toml has [default_material] ε = 0.4 and no [[materials]]: every pair takes it.
TEST(SceneJson, TheDefaultMaterialResolved) {
  const json j = sceneJson("polygon_drop");
  EXPECT_EQ(j["default_material"]["restitution"].get<double>(), 0.4);
  const std::vector<std::vector<std::string>> pairs = {
      {"triangle", "hexagon", "body"}, {"triangle", "ground", "plane"}, {"hexagon", "ground", "plane"}};
  ASSERT_EQ(j["contacts"].size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const json& c = j["contacts"][i];
    EXPECT_EQ(c["body"], pairs[i][0]);
    EXPECT_EQ(c["other"], pairs[i][1]);
    EXPECT_EQ(c["other_kind"], pairs[i][2]);
    EXPECT_EQ(c["restitution"].get<double>(), 0.4);
    EXPECT_EQ(c["from"], "default_material");
  }
}

// Oracle: a triangle of sides a, b, c has I_G = m (a² + b² + c²)/36; polygon_drop's, (0, 0), (1, 0), (0.4, 0.8) of
// 1 kg, has 1 + 1 + 0.8 over 36. Its outline is counter-clockwise about its centroid (0.4667, 0.2667).
TEST(SceneJson, APolygonsInertiaAndOutlineAsCoreUsesThem) {
  const json j = sceneJson("polygon_drop");
  const json& triangle = j["bodies"][0];
  ASSERT_EQ(triangle["name"], "triangle");
  const Scene loaded = loadScene("polygon_drop");
  EXPECT_EQ(triangle["inertia"].get<double>(), pba::RigidWorld::inertiaAboutG(loaded.bodies[0]));
  EXPECT_NEAR(triangle["inertia"].get<double>(), 2.8 / 36.0, 1e-15);
  std::vector<pba::Vec2> v;
  for (const json& p : triangle["vertices"]) v.emplace_back(p[0].get<double>(), p[1].get<double>());
  ASSERT_EQ(v.size(), 3u);
  EXPECT_GT(pba::rigid2d::polygonArea(v), 0.0);  // counter-clockwise
  EXPECT_NEAR(v[0].x(), -1.4 / 3.0, 1e-15);
  EXPECT_NEAR(v[0].y(), -0.8 / 3.0, 1e-15);
  EXPECT_LT(pba::rigid2d::polygonCentroid(v).norm(), 1e-15);
  const json box = sceneJson("box_drop_flat")["bodies"][0];
  ASSERT_EQ(box["shape"], "box");
  const double m = box["mass"].get<double>(), l = box["size"][0].get<double>(), h = box["size"][1].get<double>();
  EXPECT_EQ(box["inertia"].get<double>(), m * (l * l + h * h) / 12.0);
  EXPECT_EQ(box["vertices"][2], json::array({l / 2, h / 2}));
}

// Oracle: head_on.toml: body a at [-2.0013, 0, 0] moving at [2, 0, 0]; b at rest (no velocity key: 0).
TEST(SceneJson, ABodyWithAnInitialVelocity) {
  const json j = sceneJson("head_on");
  EXPECT_EQ(j["bodies"][0]["position"], json::array({-2.0013, 0.0, 0.0}));
  EXPECT_EQ(j["bodies"][0]["velocity"], json::array({2.0, 0.0, 0.0}));
  EXPECT_EQ(j["bodies"][1]["velocity"], json::array({0.0, 0.0, 0.0}));
  EXPECT_NE(sceneText("head_on").find("\"velocity\": [2.0, 0.0, 0.0]"), std::string::npos);
}

// Oracle: the same scene gives the same bytes: twice, and by name or by path.
TEST(SceneJson, ByteStable) {
  for (const std::string scene : {"bounce_e08", "polygon_drop", "elastic_gas", "spring_damped"}) {
    const std::string first = sceneText(scene);
    EXPECT_EQ(first, sceneText(scene)) << scene;
    EXPECT_EQ(first, sceneText(std::string(PBA_SCENES_DIR) + "/" + scene + ".toml")) << scene;
  }
}

// Oracle: RFC 8259 section 7: a quote, a backslash and control characters are escaped; the output is ASCII, with
// non-ASCII characters as \u escapes (a surrogate pair above U+FFFF), and reads back as the file's text.
TEST(SceneJson, TitlesAndNotesAreEscaped) {
  const fs::path d = freshDir("scene_json_escape");
  const std::string title = "a \"quoted\" back\\slash, tab\t, é, 😀, \x01 and \x7f";
  std::ofstream(d / "odd.toml")
      << "name = \"odd\"\ntitle = \"a \\\"quoted\\\" back\\\\slash, tab\\t, é, 😀, \\u0001 and "
         "\\u007f\"\nnote = 'line 1\\n'\ndt = 0.01\nduration = 0.1\n"
         "[[bodies]]\nname = \"p\"\nshape = \"particle\"\nmass = 1.0\nposition = [0, 1, 0]\n";
  const Result r = sceneCommand(d, "odd.toml");
  ASSERT_EQ(r.code, 0) << r.err;
  for (char c : r.out) EXPECT_TRUE(static_cast<unsigned char>(c) < 0x80) << "not ASCII: " << r.out;
  for (const char* escaped :
       {"\\\"quoted\\\"", "back\\\\slash", "tab\\t", "\\u00e9", "\\ud83d\\ude00", "\\u0001", "\\u007f", "line 1\\\\n"})
    EXPECT_NE(r.out.find(escaped), std::string::npos) << escaped << " in\n" << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["title"].get<std::string>(), title);
  EXPECT_EQ(j["note"].get<std::string>(), "line 1\\n");  // a TOML literal string: backslash and n
}

// Oracle: the doc's Python snippet (standard library only) runs on a scene's JSON and prints what the doc says.
TEST(SceneJson, ThePythonSnippetOfTheDocRuns) {
  const std::string doc = slurp(kProtocolDoc);
  const std::size_t begin = doc.find("```python\n"), end = doc.find("```\n", begin + 10);
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const fs::path d = freshDir("scene_json_python");
  std::ofstream(d / "read_scene.py") << doc.substr(begin + 10, end - begin - 10);
  const Result which = pba::testing::shell(d, "command -v python3");
  ASSERT_EQ(which.code, 0) << "python3 is not installed: scripts/setup installs it";
  const Result r = pba::testing::shell(
      d, "'" PBA_CROSSCHECK_EXE "' scene bounce_e08 --json > bounce_e08.json && python3 read_scene.py bounce_e08.json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* line :
       {"bounce_e08 dt = 0.001 steps = 10000\n", "0 ball sphere m = 1.0 x0 = [0.0, 10.5, 0.0] v0 = [0.0, 0.0, 0.0]\n",
        "ball and ground e = 0.8\n"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " in\n" << r.out;
    EXPECT_NE(doc.find(std::string(line, std::strlen(line) - 1)), std::string::npos) << "the doc should show " << line;
  }
}

// Oracle: docs/cli.md: bad input prints nothing on stdout and exits 4; the unknown-command message names `scene`.
TEST(SceneJson, BadInputPrintsNothingOnStdout) {
  const fs::path d = freshDir("scene_json_bad");
  for (const std::string args : {"scene bounce_e08", "scene nope --json", "scene --json", "scene a b --json"}) {
    const Result r = pba::testing::shell(d, "'" PBA_CROSSCHECK_EXE "' " + args);
    EXPECT_EQ(r.code, 4) << args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
  const Result both = sceneCommand(d, "nope", "");
  EXPECT_NE(both.err.find("--json: is required"), std::string::npos) << both.err;
  EXPECT_NE(both.err.find("unknown scene 'nope'"), std::string::npos) << both.err;
  const Result unknown = pba::testing::shell(d, "'" PBA_CROSSCHECK_EXE "' rnu");
  const std::size_t list = unknown.err.find("the commands are ");
  ASSERT_NE(list, std::string::npos) << unknown.err;
  EXPECT_LT(unknown.err.find(" scene", list), unknown.err.find('\n', list)) << unknown.err;
}

// Oracle: docs/cli.md: a write that fails is an internal error (exit 3) with the system's reason.
TEST(SceneJson, AFailedWriteIsAnInternalError) {
  const Result r = pba::testing::shell(freshDir("scene_json_full"),
                                       "('" PBA_CROSSCHECK_EXE "' scene bounce_e08 --json >/dev/full; echo exit $?)");
  EXPECT_NE(r.err.find("internal error: writing the scene to stdout: No space left on device"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "exit 3\n");
}

// Oracle: docs/scenes.md: a polygon given clockwise and off its centroid is turned counter-clockwise and centred;
// a square of side 2 and mass 3 has I_G = 3 (2² + 2²)/12 = 2.
TEST(SceneJson, AClockwisePolygonIsTurnedAndCentred) {
  const fs::path d = freshDir("scene_json_polygon");
  std::ofstream(d / "square.toml") << "name = \"square\"\ntitle = \"t\"\nnote = \"n\"\ndimension = 2\ndt = 0.01\n"
                                      "duration = 0.1\n[[bodies]]\nname = \"sq\"\nshape = \"polygon\"\n"
                                      "vertices = [[10, 10], [10, 12], [12, 12], [12, 10]]\nmass = 3.0\n"
                                      "position = [0, 5, 0]\n";
  const Result r = sceneCommand(d, "square.toml");
  ASSERT_EQ(r.code, 0) << r.err;
  const json body = json::parse(r.out)["bodies"][0];
  EXPECT_EQ(body["vertices"], json::parse("[[1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]]"));  // reversed
  EXPECT_NEAR(body["inertia"].get<double>(), 2.0, 1e-15);
  EXPECT_EQ(body["position"], json::array({0.0, 5.0, 0.0}));
}

// A scene of `n` spheres in a row, none touching, one step long (within the run-size limit).
std::string manySpheres(int n) {
  std::string toml = "name = \"many\"\ntitle = \"t\"\nnote = \"n\"\ndt = 0.01\nduration = 0.01\n";
  for (int i = 0; i < n; ++i)
    toml += "[[bodies]]\nname = \"s" + std::to_string(i) + "\"\nshape = \"sphere\"\nradius = 0.1\nmass = 1.0\n" +
            "position = [" + std::to_string(i) + ", 1, 0]\n";
  return toml;
}

// Oracle: scene_json.h: at most 10^6 pairs are listed; 1415 spheres are 1415 * 1414 / 2 = 1000405 pairs, refused
// with the count before anything is printed, and 1414 (998991 pairs) are printed, each pair once.
TEST(SceneJson, AtMostAMillionPairs) {
  const fs::path d = freshDir("scene_json_many");
  std::ofstream(d / "many.toml") << manySpheres(1415);
  const Result refused = sceneCommand(d, "many.toml");
  EXPECT_EQ(refused.code, 4) << refused.err;
  EXPECT_EQ(refused.out, "");
  EXPECT_NE(refused.err.find("many.toml:1:1: bodies: 'many' has 1000405 pairs that can touch, more than the 1000000"),
            std::string::npos)
      << refused.err;
  std::ofstream(d / "many.toml") << manySpheres(1414);
  const Result printed =
      pba::testing::shell(d, "'" PBA_CROSSCHECK_EXE "' scene many.toml --json | grep -c '\"other_kind\": \"body\"'");
  EXPECT_EQ(printed.out, "998991\n") << printed.err;
}

// Oracle: the shortest round-trip form (std::to_chars) reads back bit for bit with strtod, and always looks like a
// real number.
TEST(JsonWriter, NumbersReadBackExactly) {
  EXPECT_EQ(jsonNumber(1.0), "1.0");
  EXPECT_EQ(jsonNumber(-0.0), "-0.0");
  EXPECT_EQ(jsonNumber(0.001), "0.001");
  EXPECT_EQ(jsonNumber(-9.81), "-9.81");
  EXPECT_EQ(jsonNumber(1e300), "1e+300");
  EXPECT_EQ(jsonNumber(1e-5), "1e-05");
  std::vector<double> values = {0.1,
                                1.0 / 3.0,
                                2.0 / 3.0,
                                5e-324,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min(),
                                0.004166666666666667,
                                123456789012345680.0};
  std::mt19937_64 bits(15);
  while (values.size() < 20000) {
    const std::uint64_t b = bits();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  for (double v : values) {
    const std::string s = jsonNumber(v);
    const double back = std::strtod(s.c_str(), nullptr);
    EXPECT_EQ(std::memcmp(&back, &v, sizeof v), 0) << s;
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s;
    EXPECT_EQ(json::parse(s).get<double>(), v) << s;
  }
}

// Oracle: JSON has no NaN or infinity; a scene cannot hold one, so printing one is a bug of crosscheck (asserted).
TEST(JsonWriterDeathTest, NonFiniteNumbersAbort) {
  EXPECT_DEATH(jsonNumber(std::numeric_limits<double>::quiet_NaN()), "assertion failed");
  EXPECT_DEATH(jsonNumber(std::numeric_limits<double>::infinity()), "assertion failed");
  EXPECT_DEATH(jsonNumber(-std::numeric_limits<double>::infinity()), "assertion failed");
}

// Oracle: RFC 3629: a byte that is not valid UTF-8 (a stray continuation, an overlong form, an encoded surrogate, a
// sequence cut short) becomes U+FFFD, and the result is still valid JSON.
TEST(JsonWriter, InvalidUtf8BecomesTheReplacementCharacter) {
  EXPECT_EQ(jsonString("\xff"), "\"\\ufffd\"");
  EXPECT_EQ(jsonString("\x80x"), "\"\\ufffdx\"");
  EXPECT_EQ(jsonString("\xc0\xaf"), "\"\\ufffd\\ufffd\"");
  EXPECT_EQ(jsonString("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");
  EXPECT_EQ(jsonString("\xe2\x82"), "\"\\ufffd\\ufffd\"");
  EXPECT_EQ(jsonString("\xf4\x90\x80\x80"), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // above U+10FFFF
  EXPECT_EQ(jsonString("\xe2\x82\xac \xf0\x9f\x98\x80"), "\"\\u20ac \\ud83d\\ude00\"");
  EXPECT_EQ(json::parse(jsonString("\xff\xfe a")).get<std::string>(), "\xef\xbf\xbd\xef\xbf\xbd a");
}
}  // namespace
