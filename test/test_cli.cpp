// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the command-line tool `spherical_wavelet` (built as bin/spherical_wavelet):
// exit codes, one-line error messages, --help, and the fit / surface / info
// commands on files the test writes. Runs the real binary.
#include <CGAL/Spherical_wavelet/internal/platform.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/version.h>

#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace fs = std::filesystem;
using K = CGAL::Simple_cartesian<double>;

namespace {

const std::string tool = SW_BINARY_DIR "/bin/spherical_wavelet";

struct Result {
  int code = -1;
  std::string out, err;
  /// Number of lines of stderr.
  long err_lines() const { return long(std::count(err.begin(), err.end(), '\n')); }
};

std::string slurp(const std::string& f) {
  std::ifstream is(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A scratch directory per test.
class Cli_test : public ::testing::Test {
protected:
  void SetUp() override {
    static int n = 0;
    dir_ = fs::temp_directory_path() / ("sw_test_cli_" + std::to_string(CGAL::Spherical_wavelet::internal::process_id()) + "_" + std::to_string(n++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::set<std::string> entries(const std::string& sub = "") const {
    std::set<std::string> s;
    for (auto& e : fs::directory_iterator(sub.empty() ? dir_ : dir_ / sub)) s.insert(e.path().filename().string());
    return s;
  }

  /// Runs the tool with `args` (each quoted), in the scratch directory, stdin closed.
  Result run(const std::vector<std::string>& args) const {
    std::string cmd = "cd " + quote(dir_.string()) + " && " + quote(tool);
    for (const auto& a : args) cmd += " " + quote(a);
    cmd += " </dev/null >" + quote(file(".out")) + " 2>" + quote(file(".err"));
    const int st = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.out = slurp(file(".out"));
    r.err = slurp(file(".err"));
    fs::remove(file(".out"));
    fs::remove(file(".err"));
    return r;
  }

  /// Expects failure with exit code `code` and exactly one line on stderr
  /// containing `part`, nothing on stdout.
  void expect_error(const std::vector<std::string>& args, int code, const std::string& part) const {
    const Result r = run(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.code, code) << joined << "\n" << r.err;
    EXPECT_EQ(r.err_lines(), 1) << joined << "\n" << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << joined << "\nexpected '" << part << "' in: " << r.err;
    EXPECT_NE(r.err.find("spherical_wavelet"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << joined << "\n" << r.out;
  }

  /// A level-`J` model of a sphere with a color channel, written to `name`.
  std::string write_sphere_model(const std::string& name, int J = 3) const {
    SW::Icosahedral_hierarchy h(J);
    std::vector<K::Point_3> nodes;
    std::map<std::string, std::vector<SW::Channel_value>> ch;
    for (std::size_t k = 0; k < SW::number_of_facets(J); ++k) {
      const auto d = h.facet_direction(J, k);
      nodes.emplace_back(2 * d[0], 2 * d[1], 2 * d[2]);
      ch["color"].push_back({0.5 + 0.5 * d[0], 0.5, 0.25});
    }
    auto m = SW::make_multiresolution_model(nodes, "spherical", ch);
    m.bbox = {-2, -2, -2, 2, 2, 2};
    m.input_points = 777;
    m.radius = 2.1;
    SW::write_model(file(name), m);
    return file(name);
  }

  /// A noisy-free ellipsoid cloud as .xyz text.
  std::string write_cloud(const std::string& name, std::size_t n = 4000) const {
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    std::ofstream os(file(name));
    os.precision(17);
    for (std::size_t i = 0; i < n; ++i) {
      double x = g(rng), y = g(rng), z = g(rng);
      const double s = std::sqrt(x * x + y * y + z * z);
      os << 2 * x / s << " " << 1.2 * y / s << " " << z / s << "\n";
    }
    return file(name);
  }

private:
  fs::path dir_;
};

} // namespace

const char* const all_commands[] = {"fit", "surface", "info", "denoise", "simplify", "label"};

TEST_F(Cli_test, NoArgumentsUnknownCommandHelp) {
  Result r = run({});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("usage: spherical_wavelet COMMAND"), std::string::npos) << r.err;

  expect_error({"frobnicate"}, 2, "unknown command 'frobnicate'");

  r = run({"--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* c : {"fit", "surface", "info"}) EXPECT_NE(r.out.find(std::string("  ") + c), std::string::npos) << c;
  EXPECT_TRUE(r.err.empty());

  for (const char* c : all_commands) {
    r = run({c, "--help"});
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_EQ(r.out.rfind(std::string("usage: spherical_wavelet ") + c, 0), 0u) << r.out;
    EXPECT_NE(r.out.find("exit status"), std::string::npos) << c;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
}

TEST_F(Cli_test, HelpCommandPrintsThatCommandsUsage) {
  for (const char* c : all_commands) {
    const Result h = run({"help", c}), own = run({c, "--help"});
    EXPECT_EQ(h.code, 0) << c << "\n" << h.err;
    EXPECT_EQ(h.out.rfind(std::string("usage: spherical_wavelet ") + c, 0), 0u) << h.out;
    EXPECT_EQ(h.out, own.out) << c;
    EXPECT_TRUE(h.err.empty()) << h.err;
  }
  expect_error({"help", "frobnicate"}, 2, "unknown command 'frobnicate'");
  expect_error({"help", "fit", "surface"}, 2, "at most one command");
  const Result general = run({"help"});
  EXPECT_EQ(general.code, 0);
  EXPECT_EQ(general.out, run({"--help"}).out);
}

TEST_F(Cli_test, VersionIsThePackagesVersion) {
  const Result r = run({"--version"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("Spherical_wavelet ") + CGAL_SPHERICAL_WAVELET_VERSION + "\n");
  EXPECT_TRUE(r.err.empty()) << r.err;
  // version.h agrees with project(... VERSION x.y.z) of the top-level CMakeLists.txt.
  const std::string cm = slurp(SW_SOURCE_DIR "/CMakeLists.txt");
  const std::string key = "project(Spherical_wavelet VERSION ";
  const std::size_t at = cm.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::size_t b = at + key.size();
  EXPECT_EQ(cm.substr(b, cm.find_first_of(" )", b) - b), CGAL_SPHERICAL_WAVELET_VERSION);
  EXPECT_EQ(std::to_string(CGAL_SPHERICAL_WAVELET_VERSION_MAJOR) + "." +
                std::to_string(CGAL_SPHERICAL_WAVELET_VERSION_MINOR) + "." +
                std::to_string(CGAL_SPHERICAL_WAVELET_VERSION_PATCH),
            CGAL_SPHERICAL_WAVELET_VERSION);
  expect_error({"--version", "fit"}, 2, "--version takes no argument");
}

TEST_F(Cli_test, QuietIsAcceptedByEveryCommand) {
  write_sphere_model("m.swm");
  write_cloud("c.xyz", 1000);
  const std::vector<std::vector<std::string>> calls = {
      {"fit", "c.xyz", "-o", "f.swm", "--level", "2", "--quiet"},
      {"surface", "m.swm", "-o", "s.off", "--quiet"},
      {"info", "m.swm", "--quiet"},
      {"denoise", "m.swm", "-o", "d.swm", "--zero-levels", "2", "--quiet"},
      {"simplify", "m.swm", "-o", "t.off", "--target-faces", "100", "--quiet"},
      {"label", "c.xyz", "--quiet"},
      {"label", "m.swm", "--json", "--quiet"}};
  for (const auto& c : calls) {
    const Result r = run(c);
    EXPECT_EQ(r.code, 0) << c[0] << "\n" << r.err;
    EXPECT_TRUE(r.out.empty() && r.err.empty()) << c[0] << "\n" << r.out << r.err;
  }
  // Quiet still fails loudly: info --quiet checks a model file.
  std::ofstream(file("text.swm")) << "hello\n";
  expect_error({"info", "text.swm", "--quiet"}, 1, "not a Spherical_wavelet model file");
}

TEST_F(Cli_test, InfoPrintsTheModel) {
  write_sphere_model("m.swm");
  const Result r = run({"info", "m.swm"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("levels        0..3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("weighting     spherical"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("channels      color"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("input points  777"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("none stored"), std::string::npos) << r.out;
}

TEST_F(Cli_test, InfoErrors) {
  expect_error({"info"}, 2, "missing MODEL");
  expect_error({"info", "absent.swm"}, 1, "cannot open model file 'absent.swm'");
  expect_error({"info", "m.swm", "--bogus"}, 2, "unknown option --bogus");
  expect_error({"info", "a.swm", "b.swm"}, 2, "unexpected argument 'b.swm'");
  // Corrupted: a flipped byte in the coefficients.
  const std::string m = write_sphere_model("m.swm");
  std::string b = slurp(m);
  b[b.size() / 2] ^= 0x20;
  std::ofstream(file("bad.swm"), std::ios::binary) << b;
  expect_error({"info", "bad.swm"}, 1, "checksum mismatch");
  // Truncated.
  std::ofstream(file("short.swm"), std::ios::binary) << slurp(m).substr(0, 500);
  expect_error({"info", "short.swm"}, 1, "truncated");
  // Not a model at all, and a directory.
  std::ofstream(file("text.swm")) << "hello\n";
  expect_error({"info", "text.swm"}, 1, "not a Spherical_wavelet model file");
  fs::create_directory(file("d.swm"));
  expect_error({"info", "d.swm"}, 1, "is a directory");
  // Cloud for the report: missing file.
  expect_error({"info", "m.swm", "--cloud", "nothing.xyz"}, 1, "nothing.xyz");
}

TEST_F(Cli_test, SurfaceOneLevelEveryFormat) {
  write_sphere_model("m.swm");
  for (const char* ext : {"off", "ply", "obj"}) {
    const std::string out = std::string("s.") + ext;
    const Result r = run({"surface", "m.swm", "--level", "2", "-o", out});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_NE(r.out.find("wrote s."), std::string::npos);
    EXPECT_TRUE(fs::is_regular_file(file(out)));
  }
  // OFF with colors: "COFF", V = 10*4^2+2 = 162, F = 320.
  std::istringstream off(slurp(file("s.off")));
  std::string head;
  std::size_t nv = 0, nf = 0;
  off >> head >> nv >> nf;
  EXPECT_EQ(head, "COFF");
  EXPECT_EQ(nv, 162u);
  EXPECT_EQ(nf, 320u);
  // The dome: 320 vertices, 162 faces; default level is the finest (3).
  Result r = run({"surface", "m.swm", "-o", "d.off", "--wireframe", "--no-color", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  std::istringstream dome(slurp(file("d.off")));
  dome >> head >> nv >> nf;
  EXPECT_EQ(head, "OFF");
  EXPECT_EQ(nv, 1280u);
  EXPECT_EQ(nf, 642u);
  EXPECT_EQ(entries(), (std::set<std::string>{"m.swm", "s.off", "s.ply", "s.obj", "d.off"})); // no temporaries
}

TEST_F(Cli_test, SimplifyWritesTheModelsColors) {
  write_sphere_model("m.swm", 3);
  // surface and dome with the color channel: COFF; with --no-color: OFF
  for (const bool wire : {false, true})
    for (const bool color : {true, false}) {
      std::vector<std::string> args{"simplify", "m.swm", "-o", "s.off", "--target-faces", "400", "--quiet"};
      if (wire) args.push_back("--wireframe");
      if (!color) args.push_back("--no-color");
      const Result r = run(args);
      ASSERT_EQ(r.code, 0) << r.err;
      std::istringstream off(slurp(file("s.off")));
      std::string head;
      off >> head;
      EXPECT_EQ(head, color ? "COFF" : "OFF") << (wire ? "wireframe" : "surface");
    }
}

TEST_F(Cli_test, SurfaceAllLevels) {
  write_sphere_model("m.swm", 2);
  Result r = run({"surface", "m.swm", "--all-levels", "out/levels"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(entries("out/levels"), (std::set<std::string>{"level_0.off", "level_1.off", "level_2.off"}));
  r = run({"surface", "m.swm", "--all-levels", "out/levels", "--wireframe", "--format", "ply"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(entries("out/levels").size(), 6u);
  EXPECT_TRUE(fs::is_regular_file(file("out/levels/dome_2.ply")));
}

TEST_F(Cli_test, SurfaceErrors) {
  write_sphere_model("m.swm", 2);
  expect_error({"surface"}, 2, "missing MODEL");
  expect_error({"surface", "m.swm"}, 2, "missing -o OUT");
  expect_error({"surface", "m.swm", "-o", "x.off", "--all-levels", "d"}, 2, "not both");
  expect_error({"surface", "m.swm", "-o", "x.stl"}, 2, "unknown mesh format '.stl' (accepted: .off, .ply, .obj)");
  expect_error({"surface", "m.swm", "-o", "noext"}, 2, "accepted: .off, .ply, .obj");
  expect_error({"surface", "m.swm", "--level", "abc", "-o", "x.off"}, 2, "--level expects an integer, got 'abc'");
  expect_error({"surface", "m.swm", "--level", "5", "-o", "x.off"}, 2, "the model has levels 0..2");
  expect_error({"surface", "m.swm", "--level", "-1", "-o", "x.off"}, 2, "--level");
  expect_error({"surface", "m.swm", "-o"}, 2, "needs a value");
  expect_error({"surface", "m.swm", "--all-levels", "d", "--format", "stl"}, 2, "--format expects off, ply or obj");
  expect_error({"surface", "absent.swm", "-o", "x.off"}, 1, "cannot open model file");
  expect_error({"surface", "m.swm", "-o", "no/such/dir/x.off"}, 1, "x.off");
  // A failed write leaves the existing target untouched.
  std::ofstream(file("keep.off")) << "old";
  fs::create_directory(file("keep_dir.off"));
  expect_error({"surface", "m.swm", "-o", "keep_dir.off"}, 1, "keep_dir.off");
  EXPECT_EQ(slurp(file("keep.off")), "old");
  EXPECT_EQ(entries(), (std::set<std::string>{"m.swm", "keep.off", "keep_dir.off"}));
}

TEST_F(Cli_test, FitThenInfoThenSurface) {
  write_cloud("c.xyz");
  Result r = run({"fit", "c.xyz", "-o", "c.swm", "--level", "3", "--weighting", "uniform", "--threads", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err; // stderr is not a terminal: no progress bar
  EXPECT_NE(r.out.find("fitted level 3 (1280 nodes) to 4000 points"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("started at level 3 from the alpha wrap"), std::string::npos) << r.out; // the default
  EXPECT_NE(r.out.find("p99/diag"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("distance from level 3's surface back to the nearest input point"), std::string::npos) << r.out;
  // The model reads back, with the stored report.
  std::optional<SW::Fit_report> rep;
  const auto m = SW::read_model<K>(file("c.swm"), &rep);
  EXPECT_EQ(m.finest_level(), 3);
  EXPECT_EQ(m.weighting(), "uniform");
  EXPECT_EQ(m.input_points, 4000u);
  ASSERT_TRUE(rep.has_value());
  ASSERT_EQ(rep->levels.size(), 4u);
  EXPECT_LT(rep->levels[3].relative_mean, rep->levels[0].relative_mean);
  EXPECT_LT(rep->levels[3].relative_mean, 0.02);

  r = run({"info", "c.swm"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("stored in the model"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("p99/diag"), std::string::npos) << r.out;
  r = run({"info", "c.swm", "--cloud", "c.xyz"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("recomputed against c.xyz"), std::string::npos) << r.out;

  // Quiet: nothing at all on success; the same model bytes whatever the thread count.
  r = run({"fit", "c.xyz", "-o", "c2.swm", "--level", "3", "--weighting", "uniform", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty() && r.err.empty()) << r.out << r.err;
  EXPECT_EQ(slurp(file("c.swm")), slurp(file("c2.swm")));

  r = run({"surface", "c.swm", "--level", "3", "-o", "c3.ply"});
  ASSERT_EQ(r.code, 0) << r.err;

  // From the sphere: no start line, and a model as good
  r = run({"fit", "c.xyz", "-o", "w.swm", "--level", "3", "--weighting", "uniform", "--start", "sphere"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("started"), std::string::npos) << r.out;
  EXPECT_NE(slurp(file("c.swm")), slurp(file("w.swm")));
  std::optional<SW::Fit_report> wrep;
  EXPECT_EQ(SW::read_model<K>(file("w.swm"), &wrep).finest_level(), 3);
  ASSERT_TRUE(wrep.has_value());
  EXPECT_LT(wrep->levels[3].relative_mean, 0.02);

  // label reads a model: the nodes of one level (default min(4, J) = 3 here)
  r = run({"label", "c.swm", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"label\""), std::string::npos) << r.out;
  r = run({"label", "c.swm", "--level", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("level 2 (320 nodes) of c.swm"), std::string::npos) << r.out;
  expect_error({"label", "c.swm", "--level", "7"}, 2, "--level 7: the model has levels 0..3");
}

TEST_F(Cli_test, FitErrors) {
  write_cloud("c.xyz", 500);
  expect_error({"fit"}, 2, "missing CLOUD");
  expect_error({"fit", "c.xyz"}, 2, "missing -o MODEL");
  expect_error({"fit", "c.xyz", "-o", "m.swm", "--matching", "closest"}, 2,
               "--matching expects directional or euclidean, got 'closest'");
  expect_error({"fit", "c.xyz", "-o", "m.swm", "--weighting", "cubic"}, 2, "--weighting expects");
  expect_error({"fit", "c.xyz", "-o", "m.swm", "--start", "cube"}, 2, "--start expects sphere or wrap, got 'cube'");
  expect_error({"fit", "c.xyz", "-o", "m.swm", "--start", "wrap", "--method", "paper"}, 2,
               "--start wrap applies to --method attraction only");
  expect_error({"fit", "c.xyz", "-o", "m.swm", "--level", "99"}, 2, "--level expects 0..13");
  expect_error({"fit", "c.xyz", "-o", "m.swm", "--level", "2.5"}, 2, "expects an integer");
  expect_error({"fit", "c.xyz", "-o", "m.swm", "--threads", "0"}, 2, "--threads");
  expect_error({"fit", "absent.xyz", "-o", "m.swm"}, 1, "absent.xyz");
  std::ofstream(file("bad.stl")) << "solid\n";
  expect_error({"fit", "bad.stl", "-o", "m.swm"}, 1, "bad.stl");
  std::ofstream(file("flat.xyz")) << "0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 1 0\n";
  expect_error({"fit", "flat.xyz", "-o", "m.swm", "--quiet"}, 1, "flat.xyz");
  expect_error({"fit", "c.xyz", "-o", "no/such/dir/m.swm", "--level", "1", "--quiet"}, 1, "m.swm");
  // No output was left behind by any failure.
  EXPECT_EQ(entries(), (std::set<std::string>{"c.xyz", "bad.stl", "flat.xyz"}));
}

// A scanner's `0 0 0` for missed returns, 40,000 times: once a stack overflow
// (SIGSEGV, nothing on stderr); now fitted once, and said.
TEST_F(Cli_test, TensOfThousandsOfRepeatedPoints) {
  write_cloud("c.xyz", 3000);
  {
    std::ofstream os(file("c.xyz"), std::ios::app);
    for (int i = 0; i < 40000; ++i) os << "0 0 0\n";
  }
  const Result r = run({"fit", "c.xyz", "-o", "m.swm", "--no-report"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("39999 points repeat the position of an earlier one"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3001 distinct points"), std::string::npos) << r.out; // the automatic level's count
}

// A genus-1 cloud: one line says the fitted genus-0 surface spans its handle; a
// genus-0 cloud and --quiet say nothing of handles.
TEST_F(Cli_test, FitSaysWhenTheCloudHasAHandle) {
  {
    std::ofstream os(file("torus.xyz"));
    os.precision(17);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0, 2 * 3.14159265358979);
    for (int i = 0; i < 8000; ++i) { // R = 1, r = 0.35 (not area-uniform: density varies)
      const double a = u(rng), b = u(rng);
      os << (1 + 0.35 * std::cos(b)) * std::cos(a) << " " << (1 + 0.35 * std::cos(b)) * std::sin(a) << " "
         << 0.35 * std::sin(b) << "\n";
    }
  }
  const Result t = run({"fit", "torus.xyz", "-o", "t.swm", "--no-report"});
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("the cloud has 1 handle at a scale of"), std::string::npos) << t.out;
  // no wrap of the torus has genus 0: the fit says it started from the sphere
  EXPECT_NE(t.out.find("started from the sphere, not the alpha wrap: no alpha wrap of genus 0"), std::string::npos)
      << t.out;
  EXPECT_NE(t.out.find("the fitted surface has genus 0 and spans it"), std::string::npos) << t.out;
  const Result q = run({"fit", "torus.xyz", "-o", "q.swm", "--quiet"});
  ASSERT_EQ(q.code, 0) << q.err;
  EXPECT_EQ(q.out, "");
  write_cloud("e.xyz", 4000);
  const Result e = run({"fit", "e.xyz", "-o", "e.swm", "--no-report"});
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(e.out.find("handle"), std::string::npos) << e.out;
}

// Five points at level 12: a warning, then a refusal before any allocation
// (once OOM-killed after 20 GB), naming what the fit would need.
TEST_F(Cli_test, AbsurdLevelIsWarnedAndRefusedByTheMemoryGuard) {
  std::ofstream(file("five.xyz")) << "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n";
  const Result r = run({"fit", "five.xyz", "-o", "m.swm", "--level", "12"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("warning: level 12 has 335544320 nodes for 5 distinct points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fitting level 12 (335544320 nodes) to 5 points needs"), std::string::npos) << r.err;
  EXPECT_EQ(r.err_lines(), 2) << r.err;
  EXPECT_FALSE(fs::exists(file("m.swm")));
}

// Every command that writes checks its output before reading anything: an
// absent or unusable input then cannot be what the error names.
TEST_F(Cli_test, OutputCheckedBeforeAnyWork) {
  write_cloud("c.xyz", 500);
  write_sphere_model("m.swm", 2);
  fs::create_directory(file("ro"));
  fs::permissions(file("ro"), fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                  fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const std::vector<std::vector<std::string>> writers = {
      {"fit", "absent.xyz", "--level", "1"},
      {"surface", "absent.swm"},
      {"denoise", "absent.swm", "--zero-levels", "1"},
      {"simplify", "absent.swm", "--target-faces", "40"}};
  for (auto c : writers) {
    const std::string ext = c[0] == "fit" || c[0] == "denoise" ? ".swm" : ".off";
    auto with = [&](const std::string& out) {
      auto v = c;
      v.insert(v.end(), {"-o", out});
      return v;
    };
    expect_error(with("nodir/x" + ext), 1, "directory 'nodir' does not exist");
    expect_error(with("ro/x" + ext), 1, "directory 'ro' is read-only");
    expect_error(with("c.xyz/x" + ext), 1, "'c.xyz' is not a directory");
    expect_error(with("c.xyz/sub/x" + ext), 1, "'c.xyz' is not a directory");
  }
  expect_error({"surface", "absent.swm", "--all-levels", "ro/levels"}, 1, "directory 'ro' is read-only");
  expect_error({"surface", "absent.swm", "--all-levels", "c.xyz/levels"}, 1, "'c.xyz' is not a directory");

  // A read-only output file is left as it is, whoever runs the tool (even root,
  // whom the system would let replace it).
  std::ofstream(file("locked.swm")) << "old";
  std::ofstream(file("locked.off")) << "old";
  for (const char* f : {"locked.swm", "locked.off"})
    fs::permissions(file(f), fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  expect_error({"fit", "c.xyz", "-o", "locked.swm", "--level", "1"}, 1, "'locked.swm': the file is read-only");
  expect_error({"denoise", "m.swm", "-o", "locked.swm", "--zero-levels", "1"}, 1, "read-only");
  expect_error({"surface", "m.swm", "-o", "locked.off"}, 1, "read-only");
  expect_error({"simplify", "m.swm", "-o", "locked.off", "--target-faces", "40"}, 1, "read-only");
  EXPECT_EQ(slurp(file("locked.swm")), "old");
  EXPECT_EQ(slurp(file("locked.off")), "old");
  // --all-levels: one read-only file of the set stops the command before it writes any.
  fs::create_directory(file("lv"));
  std::ofstream(file("lv/level_1.off")) << "old";
  fs::permissions(file("lv/level_1.off"), fs::perms::owner_read);
  expect_error({"surface", "m.swm", "--all-levels", "lv"}, 1, "read-only");
  EXPECT_EQ(entries("lv"), (std::set<std::string>{"level_1.off"}));

  // Nothing left behind: no probe file, no output.
  EXPECT_EQ(entries(), (std::set<std::string>{"c.xyz", "m.swm", "ro", "locked.swm", "locked.off", "lv"}));
  EXPECT_TRUE(entries("ro").empty());
  // A writable directory and a writable existing file are fine.
  Result r = run({"fit", "c.xyz", "-o", "m2.swm", "--level", "1", "--quiet"});
  EXPECT_EQ(r.code, 0) << r.err;
  r = run({"fit", "c.xyz", "-o", "m2.swm", "--level", "1", "--quiet"});
  EXPECT_EQ(r.code, 0) << r.err;
}

// An output that is an input would replace it; a model must be .swm, a mesh .off/.ply/.obj.
TEST_F(Cli_test, OutputIsNotAnInputAndHasItsExtension) {
  write_cloud("self.xyz", 500);
  const std::string cloud = slurp(file("self.xyz"));
  write_sphere_model("m.swm", 2);
  const std::string model = slurp(file("m.swm"));
  fs::create_directory(file("sub"));
  fs::create_symlink(file("m.swm"), file("link.swm"));
  fs::create_hard_link(file("m.swm"), file("hard.swm"));
  expect_error({"fit", "self.xyz", "-o", "self.xyz", "--level", "1"}, 2, "is the input CLOUD itself");
  expect_error({"fit", "self.xyz", "-o", "./sub/../self.xyz", "--level", "1"}, 2, "is the input CLOUD itself");
  expect_error({"denoise", "m.swm", "-o", "m.swm", "--zero-levels", "1"}, 2, "is the input MODEL itself");
  expect_error({"denoise", "m.swm", "-o", "link.swm", "--zero-levels", "1"}, 2, "is the input MODEL itself");
  expect_error({"denoise", "hard.swm", "-o", "m.swm", "--zero-levels", "1"}, 2, "is the input MODEL itself");
  expect_error({"surface", "m.swm", "-o", "m.swm"}, 2, "is the input MODEL itself");
  expect_error({"simplify", "m.swm", "-o", file("m.swm"), "--target-faces", "40"}, 2, "is the input MODEL itself");
  EXPECT_EQ(slurp(file("self.xyz")), cloud);
  EXPECT_EQ(slurp(file("m.swm")), model);

  expect_error({"fit", "self.xyz", "-o", "model.off", "--level", "1"}, 2, "a model file must end in .swm (got '.off'");
  expect_error({"fit", "self.xyz", "-o", "model", "--level", "1"}, 2, "must end in .swm (got no extension");
  expect_error({"denoise", "m.swm", "-o", "d.ply", "--zero-levels", "1"}, 2, "must end in .swm");
  expect_error({"surface", "m.swm", "-o", "s.swm"}, 2, "unknown mesh format '.swm'");
  expect_error({"simplify", "m.swm", "-o", "s.xyz", "--target-faces", "40"}, 2, "unknown mesh format '.xyz'");
  EXPECT_EQ(entries(), (std::set<std::string>{"self.xyz", "m.swm", "sub", "link.swm", "hard.swm"}));
  // Upper-case extensions are the same extensions.
  const Result r = run({"fit", "self.xyz", "-o", "M.SWM", "--level", "1", "--quiet"});
  EXPECT_EQ(r.code, 0) << r.err;
}

// --threshold with the automatic choice of levels may take none: no file that
// would pass for a denoised model, one line saying why, exit status 1.
TEST_F(Cli_test, DenoiseThatFiltersNothingSaysSoAndWritesNothing) {
  write_sphere_model("m3.swm", 3);
  expect_error({"denoise", "m3.swm", "-o", "d.swm", "--threshold", "auto"}, 1,
               "nothing done, no file written: the automatic choice of levels considers detail levels 3 and finer, "
               "and the model's detail levels are 0..2");
  expect_error({"denoise", "m3.swm", "-o", "d.swm", "--threshold", "0.01", "--quiet"}, 1, "nothing done");
  write_sphere_model("m4.swm", 4); // exact sphere: its finest details are shape, not noise
  expect_error({"denoise", "m4.swm", "-o", "d.swm", "--threshold", "auto", "--geometry-only"}, 1,
               "nothing done, no file written: no detail level looks like noise (the finest, 3, already carries shape");
  EXPECT_FALSE(fs::exists(file("d.swm")));
  // Its color channel is thresholded: written, with a note on the geometry.
  Result c = run({"denoise", "m4.swm", "-o", "c.swm", "--threshold", "auto"});
  EXPECT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.err.find("note: the geometry was not thresholded: no detail level looks like noise"), std::string::npos)
      << c.err;
  EXPECT_NE(c.out.find("color          3 hard"), std::string::npos) << c.out;
  EXPECT_EQ(c.out.find("geometry "), std::string::npos) << c.out;
  // Zeroing does something: the model is written, with a note that the
  // threshold took no level.
  Result r = run({"denoise", "m3.swm", "-o", "d.swm", "--zero-levels", "2", "--threshold", "auto"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("note: the geometry was not thresholded"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("geometry       2 zero"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(file("d.swm")));
  // Explicit levels are thresholded whatever the automatic rule says.
  r = run({"denoise", "m3.swm", "-o", "e.swm", "--threshold", "auto", "--levels", "2"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("geometry       2 hard"), std::string::npos) << r.out;
}

// Messages speak of the tool's options, not of the library's functions and
// parameters.
TEST_F(Cli_test, MessagesNameOptionsNotLibraryFunctions) {
  write_sphere_model("m.swm", 2);
  write_cloud("tiny.xyz", 50);
  write_cloud("small.xyz", 500);
  std::ofstream flat(file("flat.xyz"));
  for (int i = 0; i < 100; ++i) flat << i % 10 << " " << i / 10 << " 0\n";
  flat.close();
  const std::vector<std::string> library_words = {"label_shape", "denoise:", "zero_levels", "threshold_levels",
                                                  "min_points_per_slice", "number_of_slices", "trend_tolerance",
                                                  "reference_direction", "_"};
  auto check = [&](const std::vector<std::string>& args, int code, const std::string& part) {
    expect_error(args, code, part);
    const Result r = run(args);
    // what follows "spherical_wavelet COMMAND: "
    const std::string msg = r.err.substr(std::min(r.err.size(), r.err.find(": ") + 2));
    for (const auto& w : library_words) EXPECT_EQ(msg.find(w), std::string::npos) << w << " in: " << r.err;
  };
  check({"denoise", "m.swm", "-o", "d.swm", "--zero-levels", "5"}, 2,
        "--zero-levels 5: the model has detail levels 0..1");
  check({"denoise", "m.swm", "-o", "d.swm", "--threshold", "auto", "--levels", "1,2"}, 2,
        "--levels 2: the model has detail levels 0..1");
  check({"label", "tiny.xyz"}, 1, "50 points, at least 60 needed (6 x --min-points)");
  check({"label", "small.xyz", "--min-points", "100"}, 1, "at least 600 needed (6 x --min-points)");
  check({"label", "small.xyz", "--slices", "200"}, 1,
        "slices have at least 10 points; use fewer slices (--slices) or a lower --min-points");
  check({"label", "flat.xyz", "--min-points", "3"}, 1, "coplanar");
  check({"label", "small.xyz", "--tolerance", "inf"}, 2, "--tolerance must be a positive number");
}

// A level the model does not have is a bad option value in every command: exit 2.
TEST_F(Cli_test, MissingLevelIsAUsageErrorEverywhere) {
  write_sphere_model("m.swm", 2);
  expect_error({"surface", "m.swm", "--level", "3", "-o", "s.off"}, 2, "--level 3: the model has levels 0..2");
  expect_error({"label", "m.swm", "--level", "3"}, 2, "--level 3: the model has levels 0..2");
  expect_error({"denoise", "m.swm", "-o", "d.swm", "--zero-levels", "2"}, 2,
               "--zero-levels 2: the model has detail levels 0..1");
  expect_error({"denoise", "m.swm", "-o", "d.swm", "--zero-levels", "-1"}, 2, "--zero-levels -1");
  expect_error({"denoise", "m.swm", "-o", "d.swm", "--threshold", "auto", "--levels", "3"}, 2, "--levels 3");
  write_sphere_model("m0.swm", 0);
  expect_error({"denoise", "m0.swm", "-o", "d.swm", "--zero-levels", "0"}, 2,
               "--zero-levels 0: the model has level 0 only, no detail level");
  EXPECT_FALSE(fs::exists(file("d.swm")));
}

TEST_F(Cli_test, LabelRefusesADegenerateUpDirection) {
  write_cloud("c.xyz", 1000);
  for (const char* up : {"0,0,0", "0,-0,0", "1e999,0,0", "nan,1,0", "1,inf,0"})
    expect_error({"label", "c.xyz", "--up", up}, 2, "--up");
  expect_error({"label", "c.xyz", "--up", "0,0,0"}, 2, "non-zero finite direction");
  const Result r = run({"label", "c.xyz", "--up", "0,0,-2"});
  EXPECT_EQ(r.code, 0) << r.err;
}

// The summary line of `label` names the tags of the runs of its trend, as the
// run lines below it show them (CGAL's kitten, fitted with the paper's model:
// its slices are mostly "irregular" while its runs are ellipse and polygon).
TEST_F(Cli_test, LabelSummaryAgreesWithItsRuns) {
  auto check = [&](const std::vector<std::string>& args) {
    const Result r = run(args);
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream in(r.out);
    std::string line, trend, shapes;
    std::map<std::string, double> runs; // shape -> % of the axis, runs of the label's trend
    bool final_runs = false;
    while (std::getline(in, line)) {
      if (line.rfind("label: ", 0) == 0) {
        trend = line.substr(7, line.find(' ', 7) - 7);
        shapes = line.substr(line.find("cross-sections ") + 15);
      } else if (line.rfind("runs (", 0) == 0) {
        final_runs = true;
      } else if (final_runs && line.rfind("  slices", 0) == 0) {
        std::istringstream f(line.substr(8));
        std::string range, t, shape;
        double pc = 0;
        f >> range >> t >> shape >> pc;
        if (t == trend) runs[shape] += pc;
      }
    }
    ASSERT_FALSE(trend.empty()) << r.out;
    // "polygon", or "polygon (60%) and ellipse (40%)"
    std::map<std::string, double> named;
    std::string rest = shapes;
    for (const std::string sep : {", ", " and "})
      for (std::size_t at; (at = rest.find(sep)) != std::string::npos;) rest.replace(at, sep.size(), "|");
    std::istringstream parts(rest);
    for (std::string p; std::getline(parts, p, '|');) {
      const std::size_t open = p.find(" (");
      named[p.substr(0, open)] = open == std::string::npos ? 100 : std::stod(p.substr(open + 2));
    }
    ASSERT_EQ(named.size(), runs.size()) << r.out;
    for (const auto& [shape, pc] : runs) {
      ASSERT_TRUE(named.count(shape)) << shape << " missing from the summary:\n" << r.out;
      if (named.size() > 1) {
        EXPECT_NEAR(named[shape], pc, 0.6) << r.out;
      }
    }
    // The JSON carries the same tags.
    std::vector<std::string> json_args = args;
    json_args.push_back("--json");
    const Result j = run(json_args);
    ASSERT_EQ(j.code, 0) << j.err;
    for (const auto& [shape, pc] : runs)
      EXPECT_NE(j.out.find("{\"shape\": \"" + shape + "\", \"coverage\": "), std::string::npos) << shape << j.out;
  };
  write_cloud("c.xyz", 3000);
  check({"label", "c.xyz"});
  write_sphere_model("m.swm", 3);
  check({"label", "m.swm"});
  const std::string archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!fs::exists(archive)) {
    GTEST_SKIP() << archive << " absent (Debian's libcgal-demo): kitten case not run";
  }
  const std::string cmd = "tar xzf " + quote(archive) + " -C " + quote(file("")) + " data/points_3/kitten.xyz";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Result f = run({"fit", "data/points_3/kitten.xyz", "-o", "k.swm", "--method", "paper", "--quiet"});
  ASSERT_EQ(f.code, 0) << f.err;
  check({"label", "k.swm"});
}

// scripts/demo.sh on a cloud given relative to the caller's directory (the
// script changes directory to the repository), with an earlier run's deeper
// levels and picture left in out/: only this run's levels remain.
TEST_F(Cli_test, DemoScriptTakesARelativeCloudAndClearsItsStaleOutputs) {
  fs::create_directories(file("repo/scripts"));
  for (const char* s : {"demo.sh", "render_levels.sh", "install_deps.sh"})
    fs::copy_file(std::string(SW_SOURCE_DIR "/scripts/") + s, file(std::string("repo/scripts/") + s));
  fs::create_directories(file("repo/out"));
  for (const char* f : {"level_0.off", "level_7.off", "levels.png", "notes.txt"})
    std::ofstream(file(std::string("repo/out/") + f)) << "old";
  fs::create_directories(file("clouds"));
  write_cloud("clouds/c.xyz", 1500);
  const std::string cmd = "cd " + quote(file("")) + " && SPHERICAL_WAVELET_TOOL=" + quote(tool) +
                          " bash repo/scripts/demo.sh clouds/c.xyz >demo.out 2>demo.err </dev/null";
  const int st = std::system(cmd.c_str());
  const std::string out = slurp(file("demo.out")), err = slurp(file("demo.err"));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << out << err;
  const auto m = SW::read_model<K>(file("repo/out/c.swm"));
  std::set<std::string> expected{"c.swm", "notes.txt"};
  for (int j = 0; j <= m.finest_level(); ++j) expected.insert("level_" + std::to_string(j) + ".off");
  std::set<std::string> got = entries("repo/out");
  got.erase("levels.png"); // present only when a renderer is installed
  EXPECT_EQ(got, expected) << out << err;
  EXPECT_EQ(slurp(file("repo/out/notes.txt")), "old");
  EXPECT_NE(slurp(file("repo/out/level_0.off")), "old");
  // The picture is this run's, or the script says there is none.
  if (fs::exists(file("repo/out/levels.png"))) {
    EXPECT_NE(slurp(file("repo/out/levels.png")), "old");
    EXPECT_NE(out.find("== picture: out/levels.png"), std::string::npos) << out;
  } else {
    EXPECT_NE(out.find("== no picture"), std::string::npos) << out;
  }
  // A cloud that does not exist: one clear line, exit 2.
  const std::string bad = "cd " + quote(file("")) + " && SPHERICAL_WAVELET_TOOL=" + quote(tool) +
                          " bash repo/scripts/demo.sh clouds/none.xyz >demo.out 2>demo.err </dev/null";
  const int st2 = std::system(bad.c_str());
  EXPECT_TRUE(WIFEXITED(st2) && WEXITSTATUS(st2) == 2);
  EXPECT_EQ(slurp(file("demo.err")), "demo.sh: no such file: clouds/none.xyz\n");
}

// ------------------------------------------------------------ package structure

namespace {

/// The package headers each header of include/CGAL/Spherical_wavelet includes, by
/// path below include/ ("CGAL/Spherical_wavelet/...").
std::map<std::string, std::vector<std::string>> package_include_graph(std::vector<std::string>& problems) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(SW_SOURCE_DIR) / "include";
  std::map<std::string, std::vector<std::string>> g;
  const std::string key = "#include <CGAL/Spherical_wavelet/";
  for (const auto& e : fs::recursive_directory_iterator(root / "CGAL" / "Spherical_wavelet")) {
    if (!e.is_regular_file() || e.path().extension() != ".h") continue;
    const std::string h = fs::relative(e.path(), root).generic_string();
    auto& out = g[h];
    std::ifstream is(e.path());
    std::string line;
    bool first = true;
    while (std::getline(is, line)) {
      if (first && line.rfind("// SPDX-License-Identifier: GPL-3.0-or-later", 0) != 0)
        problems.push_back(h + ": no SPDX line first");
      first = false;
      if (line.rfind("#include \"", 0) == 0) problems.push_back(h + ": quoted include " + line);
      if (line.rfind(key, 0) == 0) out.push_back(line.substr(10, line.find('>') - 10));
    }
  }
  for (const auto& [h, inc] : g)
    for (const auto& i : inc)
      if (!g.count(i)) problems.push_back(h + " includes " + i + ", which does not exist");
  return g;
}

std::set<std::string> include_closure(const std::map<std::string, std::vector<std::string>>& g, const std::string& h) {
  std::set<std::string> seen;
  std::vector<std::string> todo{h};
  while (!todo.empty()) {
    const std::string x = todo.back();
    todo.pop_back();
    const auto it = g.find(x);
    if (it == g.end()) continue;
    for (const auto& y : it->second)
      if (seen.insert(y).second) todo.push_back(y);
  }
  return seen;
}

} // namespace

TEST(Package, IncludeGraphRunsOneWayFromEachFamilysEntryHeader) {
  std::vector<std::string> problems;
  const auto g = package_include_graph(problems);
  ASSERT_GT(g.size(), 40u);
  for (const auto& p : problems) ADD_FAILURE() << p;
  const std::string P = "CGAL/Spherical_wavelet/";
  // no cycle: no header reaches itself
  for (const auto& [h, inc] : g) EXPECT_EQ(include_closure(g, h).count(h), 0u) << h << " includes itself";
  // the data flow, cloud -> fitted dome -> coefficients -> surfaces / filters / labels:
  // no stage includes a later one
  const std::map<std::string, std::vector<std::string>> never = {
      {"fit_geodesic_dome.h",
       {"Multiresolution_model.h", "bio_haar_transform.h", "denoise.h", "selective_fusion.h", "label_shape.h",
        "model_io.h"}},
      {"bio_haar_transform.h", {"Multiresolution_model.h", "fit_geodesic_dome.h"}},
      {"Multiresolution_model.h",
       {"fit_geodesic_dome.h", "wrap_start.h", "denoise.h", "selective_fusion.h", "label_shape.h", "model_io.h",
        "write_surfaces.h"}},
      {"denoise.h", {"fit_geodesic_dome.h", "model_io.h", "selective_fusion.h"}},
      {"selective_fusion.h", {"fit_geodesic_dome.h", "model_io.h", "denoise.h"}},
      {"label_shape.h", {"fit_geodesic_dome.h", "model_io.h"}}};
  for (const auto& [h, later] : never) {
    ASSERT_TRUE(g.count(P + h)) << h;
    const auto c = include_closure(g, P + h);
    for (const auto& l : later) EXPECT_EQ(c.count(P + l), 0u) << h << " includes " << l;
  }
  // every header of a family's internal/ and Policies/ folders is reached from its entry header
  const std::map<std::string, std::string> entry = {{"internal/Selective_fusion/", "selective_fusion.h"},
                                                    {"Policies/Selective_fusion/", "selective_fusion.h"},
                                                    {"internal/Fit/", "fit_geodesic_dome.h"},
                                                    {"internal/Denoise/", "denoise.h"},
                                                    {"internal/Bio_haar/", "bio_haar_transform.h"},
                                                    {"Policies/Weighting/", "weighting.h"}};
  for (const auto& [folder, e] : entry) {
    const auto c = include_closure(g, P + e);
    std::size_t n = 0;
    for (const auto& [h, inc] : g)
      if (h.rfind(P + folder, 0) == 0) {
        ++n;
        EXPECT_EQ(c.count(h), 1u) << h << " is not reached from " << e;
      }
    EXPECT_GT(n, 0u) << folder;
  }
}
