// --set KEY=VALUE (interface.md "Command line"): every kind of key and value.
#include <gtest/gtest.h>

#include "scene_test_util.hpp"
#include "shard/scene/case_parser.hpp"

namespace shard {
namespace {

using test::data_dir;
using test::expect_input_error;
using test::test_library;

Case bc4(const std::vector<std::string>& sets) {
  return parse_case_file(data_dir() / "cases" / "bc4.toml", sets, test_library());
}
Case minimal(const std::vector<std::string>& sets) {
  return parse_case_file(data_dir() / "cases" / "minimal.toml", sets, test_library());
}

TEST(Overrides, QuotedQuantity) {
  EXPECT_EQ(bc4({"scene.spacing=\"5 um\""}).scene.spacing, 5e-6);
}

TEST(Overrides, UnquotedQuantityAndBareWords) {
  EXPECT_EQ(bc4({"scene.spacing=5 um"}).scene.spacing, 5e-6);  // not TOML: taken as a string
  EXPECT_EQ(bc4({"numerics.reconstruction=first_order"}).numerics.reconstruction, Reconstruction::first_order);
  EXPECT_EQ(bc4({"numerics.limiter=\"van_leer\""}).numerics.limiter, Limiter::van_leer);
  EXPECT_EQ(bc4({"numerics.jh2_update=iterative"}).numerics.jh2_update, Jh2Update::iterative);
  EXPECT_EQ(bc4({"scene.geometry=axisymmetric"}).scene.geometry, Geometry::axisymmetric);
}

TEST(Overrides, NumbersAndBooleans) {
  EXPECT_EQ(bc4({"numerics.cfl=0.2"}).numerics.cfl, 0.2);
  EXPECT_EQ(bc4({"numerics.h_over_spacing=2"}).numerics.h_over_spacing, 2.0);  // integer → double
  EXPECT_EQ(bc4({"scene.end_time=1e-6"}).scene.end_time, 1e-6);
  EXPECT_FALSE(bc4({"wall[0].slip=false"}).walls[0].slip);
  EXPECT_TRUE(bc4({"wall.0.tension=true"}).walls[0].tension);
}

TEST(Overrides, ArraysAndBodies) {
  const Case c = bc4({"body.flyer.velocity=[\"2076 m/s\",\"0 m/s\"]"});
  EXPECT_EQ(c.bodies[0].velocity, Vec2(2076, 0));
  EXPECT_EQ(bc4({"body.window.x=[\"10.32 mm\", \"30 mm\"]"}).bodies[2].x1, 0.03);
  EXPECT_EQ(bc4({"body[1].material=lif"}).bodies[1].material, "lif");
  EXPECT_EQ(bc4({"probe.A.radius=\"30 um\""}).probes[0].radius, 3e-5);
  EXPECT_EQ(bc4({"probe[1].radius=0.0001"}).probes[1].radius, 1e-4);
  EXPECT_EQ(bc4({"output.fields=[\"D\"]"}).output.fields, std::vector<std::string>{"D"});
}

TEST(Overrides, OutputDirectoryAndNewTables) {
  EXPECT_EQ(bc4({"output.directory=/tmp/elsewhere"}).output.directory, "/tmp/elsewhere");
  // minimal.toml has no [numerics] or [output]: they are created.
  const Case c = minimal({"numerics.kernel=cubic_spline", "output.interval=\"0.1 us\""});
  EXPECT_EQ(c.numerics.kernel, KernelKind::cubic_spline);
  EXPECT_EQ(c.output.interval, 1e-7);
}

TEST(Overrides, Materials) {
  // A case material.
  EXPECT_EQ(bc4({"material.b4c-soft.HEL=\"16 GPa\""}).material("b4c-soft").HEL, 16e9);
  // A library material the case does not define: becomes a case material based on it.
  const Case c = bc4({"material.lif.yield=\"0.5 GPa\""});
  EXPECT_EQ(c.material("lif").yield, 5e8);
  EXPECT_EQ(c.material("lif").c0, 5150.0);
  // Overriding the base changes what derives from it.
  const Case d = bc4({"material.b4c.G=\"190 GPa\""});
  EXPECT_EQ(d.material("b4c").G, 190e9);
  EXPECT_EQ(d.material("b4c-soft").G, 190e9);
  EXPECT_EQ(test_library().find("b4c")->G, 197e9);  // the library itself is untouched
}

TEST(Overrides, LaterWins) {
  EXPECT_EQ(bc4({"numerics.cfl=0.2", "numerics.cfl=0.1"}).numerics.cfl, 0.1);
}

TEST(Overrides, ValuesAreValidatedLikeTheFile) {
  expect_input_error([] { bc4({"scene.spacing=\"5 GPa\""}); },
                     {"bc4.toml: scene.spacing = \"5 GPa\"", "wrong dimension", "(from --set)"});
  expect_input_error([] { bc4({"numerics.cfl=2"}); }, {"numerics.cfl = 2", "(0, 0.9]"});
  expect_input_error([] { bc4({"body.flyer.x=[\"0 mm\", \"1 mm\"]"}); }, {"overlaps body"});
}

TEST(Overrides, Errors) {
  expect_input_error([] { bc4({"scene.spacing"}); }, {"--set: scene.spacing: expected KEY=VALUE"});
  expect_input_error([] { bc4({"=3"}); }, {"--set", "the key is empty"});
  expect_input_error([] { bc4({"numerics.cfll=0.3"}); }, {"--set: numerics.cfll = 0.3: unknown key (did you mean \"cfl\"?)"});
  expect_input_error([] { bc4({"body.flyer.colour=red"}); }, {"--set: body.flyer.colour = red: unknown key"});
  expect_input_error([] { bc4({"body.ghost.velocity=[0, 0]"}); },
                     {"--set: body.ghost.velocity = [0, 0]", "no body named \"ghost\"", "flyer, target, window"});
  expect_input_error([] { bc4({"probe.Z.radius=0"}); }, {"--set: probe.Z.radius", "no probe named \"Z\""});
  expect_input_error([] { bc4({"wall[5].slip=false"}); }, {"--set: wall[5].slip = false", "no wall with index 5"});
  expect_input_error([] { bc4({"wall.left.slip=false"}); }, {"--set: wall.left.slip", "walls have no names"});
  expect_input_error([] { bc4({"material.unobtainium.G=1"}); },
                     {"--set: material.unobtainium.G = 1", "no material \"unobtainium\""});
  expect_input_error([] { bc4({"material.b4c.colour=1"}); }, {"--set: material.b4c.colour", "unknown key"});
  expect_input_error([] { bc4({"solver.threads=4"}); }, {"--set: solver.threads = 4", "unknown key"});
  expect_input_error([] { bc4({"scene=1"}); }, {"--set: scene = 1", "expected scene.KEY"});
  expect_input_error([] { bc4({"body.flyer=1"}); }, {"--set: body.flyer = 1"});
  expect_input_error([] { bc4({"wall[x].slip=true"}); }, {"--set: wall[x].slip", "malformed key"});
  expect_input_error([] { bc4({"body.flyer[0].x=1"}); }, {"--set: body.flyer[0].x"});
}

}  // namespace
}  // namespace shard
