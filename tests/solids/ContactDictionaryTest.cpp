// The `contact` block of constant/solidsDict (libraries/solids ContactDictionary.hpp) and
// the bodies' `material`: defaults, per-pair overrides, the walls' material, the annotated
// example, and every bad input a FatalIOError naming the file and the line.
#include "solids/ContactDictionary.hpp"

#include "core/Error.hpp"
#include "solids/SolidsDict.hpp"

#include <gtest/gtest.h>
#include <string>

namespace gcsph::solids {
namespace {

const char* const fileName = "constant/solidsDict";

SolidsDict parse(const std::string& text)
{
  return readSolidsDict(core::Dictionary::parse(text, fileName), ".");
}

// Three bodies of materials glass, glass and steel (lines 4-6), then `contact` (line 8 on).
std::string withContact(const std::string& contact)
{
  return "gravity (0 -9.81 0);\n"
         "bodies\n"
         "{\n"
         "    a { shape { type sphere; radius 1e-3; } density 2500; position (0 0 0); material glass; }\n"
         "    b { shape { type sphere; radius 1e-3; } density 2500; position (1 0 0); material glass; }\n"
         "    c { shape { type cuboid; size (1e-3 1e-3 1e-3); } density 7800; position (2 0 0); material steel; }\n"
         "}\n"
         "contact\n"
         "{\n" +
         contact + "}\n";
}

void expectError(const std::string& text, int line, const std::string& fragment)
{
  try {
    parse(text);
    ADD_FAILURE() << "no error for\n" << text;
  } catch (const core::FatalIOError& e) {
    EXPECT_EQ(e.where().file, fileName) << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << "expected '" << fragment << "' in\n"
                                                                       << e.what();
  }
}

TEST(ContactDictionary, DefaultsAndPairOverrides)
{
  const SolidsDict s =
      parse(withContact("    default { restitution 0.9; contactTime 1e-4; friction 0.3; }\n"
                        "    pairs\n"
                        "    {\n"
                        "        glassOnSteel { materials (steel glass); restitution 0.5; }\n"
                        "        steelOnWall  { materials (steel wall); friction 0.1; contactTime 2e-4; rollingFriction 0.01; }\n"
                        "    }\n"
                        "    substepsPerContactTime 40;\n"));
  const ContactSettings& c = s.contact;
  ASSERT_TRUE(c.enabled);
  EXPECT_EQ(c.materials, (std::vector<std::string>{"glass", "steel", "wall"}));
  EXPECT_EQ(s.bodies[0].material, "glass");
  EXPECT_EQ(s.bodies[2].material, "steel");
  const int glass = c.material("glass"), steel = c.material("steel"), wall = c.material("wall");
  // glass-glass and glass-wall: the defaults.
  for (int other : {glass, wall}) {
    const ContactParameters& p = c.parameters(glass, other);
    EXPECT_EQ(p.restitution, 0.9);
    EXPECT_EQ(p.contactTime, 1e-4);
    EXPECT_EQ(p.friction, 0.3);
    EXPECT_DOUBLE_EQ(p.tangentialStiffnessRatio, 2.0 / 7.0);
    EXPECT_EQ(p.rollingFriction, 0.0);
  }
  // Overrides, both ways round, the rest from the defaults.
  for (const ContactParameters* p : {&c.parameters(glass, steel), &c.parameters(steel, glass)}) {
    EXPECT_EQ(p->restitution, 0.5);
    EXPECT_EQ(p->friction, 0.3);
    EXPECT_EQ(p->contactTime, 1e-4);
  }
  EXPECT_EQ(c.parameters(wall, steel).friction, 0.1);
  EXPECT_EQ(c.parameters(wall, steel).rollingFriction, 0.01);
  EXPECT_EQ(c.parameters(steel, wall).contactTime, 2e-4);
  EXPECT_EQ(c.parameters(steel, wall).restitution, 0.9);
  EXPECT_EQ(c.substepsPerContactTime, 40);
  EXPECT_EQ(c.meshSphereSpacing, 0.0);
  EXPECT_THROW(c.material("rubber"), core::Error);
}

TEST(ContactDictionary, OffWithoutTheBlockAndBodiesDefaultToSolid)
{
  const SolidsDict s = parse("gravity (0 -9.81 0);\n"
                             "bodies { a { shape { type sphere; radius 1e-3; } density 2500; position (0 0 0); } }\n");
  EXPECT_FALSE(s.contact.enabled);
  EXPECT_EQ(s.bodies[0].material, "solid");
  const SolidsDict t = parse("gravity (0 -9.81 0);\n"
                             "bodies { a { shape { type sphere; radius 1e-3; } density 2500; position (0 0 0); } }\n"
                             "contact { default { restitution 0.7; contactTime 1e-3; } meshSphereSpacing 1e-4; }\n");
  ASSERT_TRUE(t.contact.enabled);
  EXPECT_EQ(t.contact.materials, (std::vector<std::string>{"solid", "wall"}));
  EXPECT_EQ(t.contact.parameters(0, 1).friction, 0.0);
  EXPECT_EQ(t.contact.substepsPerContactTime, 20);
  EXPECT_EQ(t.contact.meshSphereSpacing, 1e-4);
}

TEST(ContactDictionary, HertzModel)
{
  const SolidsDict s =
      parse(withContact("    default { model hertz; restitution 0.6; youngsModulus 1e7; impactSpeed 0.2; }\n"
                        "    pairs\n"
                        "    {\n"
                        "        steelOnWall { materials (steel wall); poissonRatio 0.25; }\n"
                        "        glassOnGlass { materials (glass glass); model linear; contactTime 1e-4; }\n"
                        "    }\n"));
  const ContactSettings& c = s.contact;
  const int glass = c.material("glass"), steel = c.material("steel"), wall = c.material("wall");
  const ContactParameters& d = c.parameters(glass, steel);
  EXPECT_TRUE(d.hertz);
  EXPECT_EQ(d.restitution, 0.6);
  EXPECT_EQ(d.youngsModulus, 1e7);
  EXPECT_EQ(d.poissonRatio, 0.3);
  EXPECT_EQ(d.impactSpeed, 0.2);
  EXPECT_TRUE(c.parameters(wall, steel).hertz);
  EXPECT_EQ(c.parameters(wall, steel).poissonRatio, 0.25);
  EXPECT_FALSE(c.parameters(glass, glass).hertz);
  EXPECT_EQ(c.parameters(glass, glass).contactTime, 1e-4);
  const std::string hertz = "    default { model hertz; restitution 0.6; youngsModulus 1e7; impactSpeed 0.2; }\n";
  expectError(withContact("    default { model hertz; restitution 0.6; impactSpeed 0.2; }\n"), 10, "youngsModulus");
  expectError(withContact("    default { model hertz; restitution 0.6; youngsModulus 1e7; }\n"), 10, "impactSpeed");
  expectError(withContact("    default { model hertz; restitution 0.6; youngsModulus 1e7; impactSpeed 0.2; "
                          "contactTime 1e-3; }\n"),
              10, "contactTime is for the linear model");
  expectError(withContact("    default { model hertz; restitution 0.6; youngsModulus -1; impactSpeed 0.2; }\n"), 10,
              "youngsModulus = -1 must be positive");
  expectError(withContact("    default { model hertz; restitution 0.6; youngsModulus 1e7; poissonRatio 0.5; "
                          "impactSpeed 0.2; }\n"),
              10, "poissonRatio = 0.5 must be in [0, 0.5)");
  expectError(withContact("    default { restitution 0.6; contactTime 1e-3; youngsModulus 1e7; }\n"), 10,
              "youngsModulus is for the Hertz model");
  expectError(withContact("    default { model hertzian; restitution 0.6; contactTime 1e-3; }\n"), 10, "hertz");
  expectError(withContact(hertz + "    pairs\n    {\n        p { materials (glass glass); model linear; }\n    }\n"),
              13, "contactTime");
}

TEST(ContactDictionary, BadInputNamesTheFileAndLine)
{
  const std::string ok = "    default { restitution 0.9; contactTime 1e-4; }\n";
  expectError(withContact("    default { restitutio 0.9; contactTime 1e-4; }\n"), 10, "restitution");
  expectError(withContact("    default { contactTime 1e-4; }\n"), 10, "restitution");
  expectError(withContact("    pairs { }\n"), 8, "no `default` block");
  expectError(withContact("    default { restitution 1.5; contactTime 1e-4; }\n"), 10, "in (0, 1]");
  expectError(withContact("    default { restitution 0.5; contactTime -1; }\n"), 10,
              "contactTime = -1 must be positive");
  expectError(withContact("    default { restitution 0.5; contactTime 1e-4; friction -0.1; }\n"), 10,
              "friction = -0.1");
  expectError(withContact("    default { restitution 0.5; contactTime 1e-4; rollingFriction -1; }\n"), 10,
              "rollingFriction = -1 must be zero or positive");
  expectError(withContact(ok + "    substepsPerContactTime 0;\n"), 11, "at least 1");
  expectError(withContact(ok + "    meshSphereSpacing 0;\n"), 11, "meshSphereSpacing = 0");
  expectError(withContact(ok + "    sub 3;\n"), 11, "sub");
  expectError(withContact(ok + "    pairs\n    {\n        p { materials (glass rubber); restitution 0.5; }\n    }\n"),
              13, "no body has the material 'rubber' (the materials are: glass, steel, wall)");
  expectError(withContact(ok + "    pairs\n    {\n        p { materials (glass); }\n    }\n"), 13, "two materials");
  expectError(withContact(ok + "    pairs\n    {\n        p { materials (glass steel); }\n"
                               "        q { materials (steel glass); friction 1; }\n    }\n"),
              14, "already set by pair 'p'");
  expectError(withContact(ok + "    pairs\n    {\n        p { materials (glass wall); restitution 2; }\n    }\n"), 13,
              "restitution = 2");
  expectError(withContact(ok + "    pairs\n    {\n        p 3;\n    }\n"), 13, "must be a dictionary");
  expectError("gravity (0 -9.81 0);\n"
              "bodies { a { shape { type sphere; radius 1e-3; } density 2500; position (0 0 0); material wall; } }\n",
              2, "the material 'wall' is the domain's walls'");
}

// The annotated example etc/solidsDict has a contact block with a pair override.
TEST(ContactDictionary, TheAnnotatedExampleReads)
{
  const SolidsDict s =
      readSolidsDict(core::Dictionary::read(std::filesystem::path(GCSPH_SOURCE_DIR) / "etc/solidsDict"), ".");
  ASSERT_TRUE(s.contact.enabled);
  const int steel = s.contact.material("steel"), wall = s.contact.material("wall");
  EXPECT_EQ(s.contact.parameters(0, 0).restitution, 0.9);
  EXPECT_EQ(s.contact.parameters(steel, wall).restitution, 0.5);
  EXPECT_EQ(s.contact.parameters(wall, steel).friction, 0.2);
}

} // namespace
} // namespace gcsph::solids
