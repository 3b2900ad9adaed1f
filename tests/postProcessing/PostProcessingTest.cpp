// gcsphSample, gcsphCompareLines and gcsphToVTK through their command lines. The case is
// tutorials/cavity at delta0 = 0.05 (800 fluid + 1136 boundary particles) filled by
// gcsphFillFluid; times 0 and 0.5 get linear fields U = a + G x, p = c + g.x in both
// clouds, so the corrected interpolation must return them exactly (1e-10) anywhere in the
// box, walls and corners included.
#include "core/FieldIO.hpp"
#include "io/Table.hpp"

#include <gtest/gtest.h>
#ifdef GCSPH_HAVE_VTK
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#endif

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace gcsph::test {
namespace {

namespace fs = std::filesystem;

core::Vector linearU(const core::Vector& x)
{
  return {0.3 + 1.0 * x[0] - 2.0 * x[1] + 0.5 * x[2], -0.7 + 0.25 * x[0] + 3.0 * x[1] - x[2],
          0.1 - 0.5 * x[0] + 0.125 * x[1] + 2.0 * x[2]};
}
double linearP(const core::Vector& x)
{
  return 100.0 - 20.0 * x[0] + 7.0 * x[1] + 3.0 * x[2];
}

struct Result {
  int rc;
  std::string output;
};

Result runTool(const std::string& command)
{
  const fs::path log = fs::temp_directory_path() / ("gcsphPostLog-" + std::to_string(::getpid()));
  const int status = std::system((std::string(GCSPH_BIN_DIR) + "/" + command + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

class PostProcessing : public ::testing::Test {
protected:
  static fs::path caseDir;

  static void SetUpTestSuite()
  {
    caseDir = fs::temp_directory_path() / ("gcsphPostCase-" + std::to_string(::getpid()));
    fs::remove_all(caseDir);
    fs::copy(fs::path(GCSPH_SOURCE_DIR) / "tutorials/cavity", caseDir, fs::copy_options::recursive);
    for (const char* f : {"log.gcsphFillFluid", "log.gcsphCheckParticles"}) fs::remove(caseDir / f);
    fs::remove_all(caseDir / "0");
    const fs::path pd = caseDir / "system/particleDict";
    std::ifstream in(pd);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto at = text.find("delta0      0.01;");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 17, "delta0      0.05;");
    std::ofstream(pd) << text;
    // The paper's symmetry planes on z (the tutorial has periodic z, which at delta0 = 0.05
    // would need a period of 0.3): this test's counts are those of the symmetry layers.
    const fs::path bc = caseDir / "constant/boundaryConditions";
    std::ofstream(bc) << "FoamFile { version 2.0; format ascii; class dictionary; object boundaryConditions; }\n"
                         "xMin { type noSlip; } xMax { type noSlip; } yMin { type noSlip; }\n"
                         "yMax { type movingWall; U (1 0 0); } zMin { type symmetry; } zMax { type symmetry; }\n";
    const Result r = runTool("gcsphFillFluid -case " + caseDir.string());
    ASSERT_EQ(r.rc, 0) << r.output;
    fs::copy(caseDir / "0", caseDir / "0.5", fs::copy_options::recursive);
    for (const char* time : {"0", "0.5"})
      for (const char* cloud : {"fluid", "boundary"}) {
        const fs::path dir = caseDir / time / "lagrangian" / cloud;
        const auto x = core::readVectorField(dir / "positions");
        std::vector<core::Vector> u;
        std::vector<double> p;
        for (const auto& xi : x) {
          u.push_back(linearU(xi));
          p.push_back(linearP(xi));
        }
        core::writeVectorField(dir / "U", u, core::WriteFormat::binary);
        core::writeScalarField(dir / "p", p, core::WriteFormat::binary);
      }
  }
  static void TearDownTestSuite() { fs::remove_all(caseDir); }

  static void writeSampleDict(const std::string& body)
  {
    std::ofstream(caseDir / "system/testSampleDict") << "FoamFile { version 2.0; format ascii; class dictionary; "
                                                        "object testSampleDict; }\n"
                                                     << body;
  }
};
fs::path PostProcessing::caseDir;

TEST_F(PostProcessing, SampleIsExactForLinearFields)
{
  // Lines through the box corner to corner, along a wall, and points on the walls.
  writeSampleDict("lines { diag { start (0 0 0); end (1 1 0.1); nPoints 41; fields (U p); }\n"
                  "        wall { start (0 0.3 0.05); end (1 0.3 0.05); nPoints 17; fields (p U); } }\n"
                  "points { probes { points ((0.5 0.5 0.05) (0 1 0.1) (0.123 0.456 0.0789)); fields (p); } }\n");
  const Result r = runTool("gcsphSample -case " + caseDir.string() + " -dict system/testSampleDict -time 0.5");
  ASSERT_EQ(r.rc, 0) << r.output;
  double worst = 0;
  for (const char* set : {"diag", "wall", "probes"}) {
    const io::Table t = io::readTable(caseDir / "postProcessing/sample/0.5" / (std::string(set) + ".xy"));
    const bool withU = std::string(set) != "probes";
    std::vector<std::string> expected{"distance", "x", "y", "z"};
    if (std::string(set) == "diag") expected.insert(expected.end(), {"Ux", "Uy", "Uz", "p"});
    if (std::string(set) == "wall") expected.insert(expected.end(), {"p", "Ux", "Uy", "Uz"});
    if (!withU) expected.push_back("p");
    EXPECT_EQ(t.columns, expected) << set;
    ASSERT_FALSE(t.rows.empty());
    for (const auto& row : t.rows) {
      const core::Vector x{row[1], row[2], row[3]};
      const core::Vector u = linearU(x);
      worst = std::max(worst, std::abs(row[t.column("p")] - linearP(x)) / 100.0);
      if (withU)
        for (int a = 0; a < 3; ++a)
          worst = std::max(worst, std::abs(row[t.column(std::string("U") + "xyz"[a])] - u[a]));
    }
  }
  std::printf("linear fields sampled with max error %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
  const io::Table diag = io::readTable(caseDir / "postProcessing/sample/0.5/diag.xy");
  EXPECT_EQ(diag.rows.size(), 41u);
  EXPECT_NEAR(diag.rows.back()[0], std::sqrt(2.01), 1e-15);
  EXPECT_EQ(diag.rows.back()[3], 0.1);
  // Default time: the latest only.
  const Result latest = runTool("gcsphSample -case " + caseDir.string() + " -dict system/testSampleDict");
  ASSERT_EQ(latest.rc, 0) << latest.output;
  EXPECT_NE(latest.output.find("Time 0.5:"), std::string::npos);
  EXPECT_EQ(latest.output.find("Time 0:"), std::string::npos);
}

TEST_F(PostProcessing, SampleParticleSetListsTheParticlesInItsBox)
{
  writeSampleDict("particles { slab { min (0 0 0); max (1 1 0.05); fields (U p); }\n"
                  "            none { min (2 2 2); max (3 3 3); fields (p); } }\n");
  const Result r = runTool("gcsphSample -case " + caseDir.string() + " -dict system/testSampleDict -time 0.5");
  ASSERT_EQ(r.rc, 0) << r.output;
  // No fit for particle sets alone.
  EXPECT_EQ(r.output.find("B fallbacks"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sample set 'none'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no particle in the box"), std::string::npos) << r.output;
  const io::Table t = io::readTable(caseDir / "postProcessing/sample/0.5/slab.xy");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"x", "y", "z", "kind", "Ux", "Uy", "Uz", "p"}));
  // The particles with 0 <= z <= 0.05, fluid then boundary in file order, by brute force.
  std::vector<core::Vector> expected;
  std::vector<int> expectedKind;
  for (const char* cloud : {"fluid", "boundary"}) {
    const fs::path dir = caseDir / "0.5/lagrangian" / cloud;
    const auto x = core::readVectorField(dir / "positions");
    const auto kind = core::readLabelField(dir / "kind");
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i][2] >= 0 && x[i][2] <= 0.05) {
        expected.push_back(x[i]);
        expectedKind.push_back(kind[i]);
      }
  }
  ASSERT_EQ(t.rows.size(), expected.size());
  ASSERT_GT(expected.size(), 800u); // a fluid layer and the walls' and the symmetry plane's particles
  int symmetry = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const auto& row = t.rows[k];
    for (int a = 0; a < 3; ++a) EXPECT_EQ(row[a], expected[k][a]) << k;
    EXPECT_EQ(row[3], expectedKind[k]) << k;
    symmetry += row[3] == 2;
    const core::Vector u = linearU(expected[k]);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(row[4 + a], u[a], 1e-12) << k;
    EXPECT_NEAR(row[7], linearP(expected[k]), 1e-10) << k;
  }
  EXPECT_GT(symmetry, 0);
  EXPECT_TRUE(io::readTable(caseDir / "postProcessing/sample/0.5/none.xy").rows.empty());
}

TEST_F(PostProcessing, SampleErrors)
{
  const auto expectError = [](const std::string& args, const std::string& fragment) {
    const Result r = runTool("gcsphSample -case " + caseDir.string() + " -dict system/testSampleDict " + args);
    EXPECT_NE(r.rc, 0) << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << "expected: " << fragment << "\ngot: " << r.output;
  };
  writeSampleDict("lines { far { start (0.5 0.5 0.05); end (3 3 0.05); nPoints 6; fields (p); } }\n");
  expectError("", "sample set 'far' (");
  expectError("", "system/testSampleDict:2:9): 4 points");
  expectError("", "points have no particle within the support radius");
  expectError("", "point 5 (3 3 0.05)");
  const Result nan = runTool("gcsphSample -case " + caseDir.string() + " -dict system/testSampleDict -noSupportAsNaN");
  EXPECT_EQ(nan.rc, 0) << nan.output;
  EXPECT_NE(nan.output.find("written as nan"), std::string::npos) << nan.output;
  writeSampleDict("lines { l { start (0 0 0); end (1 1 0); nPoints 6; fields (T); } }\n");
  expectError("", "cannot sample field 'T'");
  writeSampleDict("lines { l { start (0 0 0); end (1 1 0); nPoints 6; fields (kind); } }\n");
  expectError("", "only scalarField and vectorField can be interpolated");
  writeSampleDict("lines { l { start (0 0 0); end (1 1 0);\n nPoints 6; feilds (p); } }\n");
  expectError("", "testSampleDict:3:13: error: keyword 'lines/l/feilds'");
  expectError("", "did you mean 'fields'");
  expectError("-time 7", "7");
}

TEST_F(PostProcessing, CompareLines)
{
  // A synthetic sample: the Ghia u profile itself (17 points), and the same + 0.05.
  fs::create_directories(caseDir / "postProcessing/sample/0.5");
  const std::string ref = (fs::path(GCSPH_SOURCE_DIR) / "etc/referenceData/ghia1982-re100.dat").string();
  std::ifstream in(ref);
  std::string line;
  io::Table exact, shifted;
  exact.columns = shifted.columns = {"distance", "x", "y", "z", "Ux"};
  bool inU = false;
  while (std::getline(in, line)) {
    if (line.rfind("[", 0) == 0) inU = line.rfind("[u-vertical-centreline]", 0) == 0;
    else if (inU && !line.empty() && line[0] != '#') {
      double y, u;
      std::istringstream(line) >> y >> u;
      exact.rows.push_back({y, 0.5, y, 0.05, u});
      shifted.rows.push_back({y, 0.5, y, 0.05, u + 0.05});
    }
  }
  ASSERT_EQ(exact.rows.size(), 17u);
  io::writeTable(caseDir / "postProcessing/sample/0.5/exact.xy", exact);
  io::writeTable(caseDir / "postProcessing/sample/0.5/shifted.xy", shifted);
  const auto writeDict = [](const std::string& body) {
    std::ofstream(caseDir / "system/testCompareDict") << "FoamFile { version 2.0; format ascii; class dictionary; "
                                                         "object testCompareDict; }\ncomparisons {\n"
                                                      << body << "}\n";
  };
  const std::string entry = "{ line exact; field Ux; abscissa y; reference \"ghia1982-re100.dat\"; "
                            "section u-vertical-centreline; scale 0.5; excludeEnds yes; }\n";
  std::string shiftedEntry = entry;
  shiftedEntry.replace(shiftedEntry.find("exact"), 5, "shifted");
  writeDict("same " + entry + "moved " + shiftedEntry);
  const std::string cmd = "gcsphCompareLines -case " + caseDir.string() + " -dict system/testCompareDict";
  Result r = runTool(cmd);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("line exact field Ux maxDeviation 0.0000e+00 meanDeviation 0.0000e+00"), std::string::npos)
      << r.output;
  // 0.05 / scale 0.5 = 0.1 at every point.
  EXPECT_NE(r.output.find("line shifted field Ux maxDeviation 1.0000e-01 meanDeviation 1.0000e-01"), std::string::npos)
      << r.output;
  const io::Table dat = io::readTable(caseDir / "postProcessing/compareLines/0.5/moved.dat");
  EXPECT_EQ(dat.columns, (std::vector<std::string>{"y", "reference", "sampled", "deviation"}));
  EXPECT_EQ(dat.rows.size(), 15u);  // 17 - 2 ends (y = 0 and y = 1)
  EXPECT_NEAR(dat.rows[3][3], 0.1, 1e-12);
  // Tolerance: exit code.
  EXPECT_EQ(runTool(cmd + " -tolerance 0.11").rc, 0);
  r = runTool(cmd + " -tolerance 0.09");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("exceeds -tolerance"), std::string::npos) << r.output;

  const auto expectError = [&](const std::string& body, const std::string& fragment) {
    writeDict(body);
    const Result e = runTool(cmd);
    EXPECT_NE(e.rc, 0) << e.output;
    EXPECT_NE(e.output.find(fragment), std::string::npos) << "expected: " << fragment << "\ngot: " << e.output;
  };
  expectError("a { line nothere; field Ux; abscissa y; reference \"ghia1982-re100.dat\"; section u-vertical-centreline; }",
              "nothere.xy does not exist; run gcsphSample -time 0.5 first");
  expectError("a { line exact; field Uy; abscissa y; reference \"ghia1982-re100.dat\"; section u-vertical-centreline; }",
              "has no column 'Uy'; its columns are: distance x y z Ux");
  expectError("a { line exact; field Ux; abscissa x; reference \"ghia1982-re100.dat\"; section u-vertical-centreline; }",
              "the chosen abscissa does not vary along the line");
  expectError("a { line exact; field Ux; abscissa w; reference \"ghia1982-re100.dat\"; section u-vertical-centreline; }",
              "expected one of 'x', 'y', 'z', 'distance'");
  expectError("a { line exact; field Ux; abscissa y; reference \"nofile.dat\"; section u-vertical-centreline; }",
              "reference file 'nofile.dat' not found");
  expectError("a { line exact; field Ux; abscissa y; reference \"ghia1982-re100.dat\"; section u; }",
              "has no section [u]");
  expectError("a { line exact; field Ux; abscissa y; reference \"ghia1982-re100.dat\"; section u-vertical-centreline; "
              "scale -1; }",
              "scale must be a positive number");
  expectError("a { line exact; field Ux; abscisa y; reference \"ghia1982-re100.dat\"; section u-vertical-centreline; }",
              "did you mean 'abscissa'");
}

TEST_F(PostProcessing, CavityDictionariesAreValid)
{
  // The tutorial's own sampleDict and compareLinesDict run on the linear fields (the
  // deviations are meaningless here; the point is that the chain runs).
  ASSERT_EQ(runTool("gcsphSample -case " + caseDir.string() + " -time 0.5").rc, 0);
  const Result r = runTool("gcsphCompareLines -case " + caseDir.string() + " -time 0.5");
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("line uVertical field Ux maxDeviation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line vHorizontal field Uy maxDeviation"), std::string::npos) << r.output;
}

#ifdef GCSPH_HAVE_VTK
TEST_F(PostProcessing, ToVTK)
{
  fs::remove_all(caseDir / "VTK");
  const Result r = runTool("gcsphToVTK -case " + caseDir.string());
  ASSERT_EQ(r.rc, 0) << r.output;
  const std::string name = caseDir.filename().string();
  std::ifstream in(caseDir / "VTK" / (name + ".pvd"));
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("timestep=\"0\" group=\"\" part=\"0\" file=\"" + name + "_0.vtp\""), std::string::npos);
  EXPECT_NE(ss.str().find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"" + name + "_1.vtp\""), std::string::npos);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((caseDir / "VTK" / (name + "_1.vtp")).c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 1936);
  for (const char* f : {"U", "p", "rho", "mass", "kind", "n", "dS", "bodyId", "cloud"})
    EXPECT_NE(poly->GetPointData()->GetArray(f), nullptr) << f;
  double worst = 0;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    core::Vector x;
    poly->GetPoint(i, x.data());
    worst = std::max(worst, std::abs(poly->GetPointData()->GetArray("p")->GetComponent(i, 0) - linearP(x)));
    worst = std::max(worst, std::abs(poly->GetPointData()->GetArray("U")->GetComponent(i, 1) - linearU(x)[1]));
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_EQ(poly->GetPointData()->GetArray("cloud")->GetComponent(799, 0), 0.0);
  EXPECT_EQ(poly->GetPointData()->GetArray("cloud")->GetComponent(800, 0), 1.0);
  // -latestTime rewrites only the last one; the series still lists both.
  const auto before = fs::last_write_time(caseDir / "VTK" / (name + "_0.vtp"));
  ASSERT_EQ(runTool("gcsphToVTK -case " + caseDir.string() + " -latestTime").rc, 0);
  EXPECT_EQ(fs::last_write_time(caseDir / "VTK" / (name + "_0.vtp")), before);
  std::ifstream again(caseDir / "VTK" / (name + ".pvd"));
  std::stringstream s2;
  s2 << again.rdbuf();
  EXPECT_EQ(s2.str(), ss.str());
  for (const auto& e : fs::directory_iterator(caseDir / "VTK"))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}
#endif

}  // namespace
}  // namespace gcsph::test
