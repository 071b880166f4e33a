// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the model's outputs: model_io.h (file format round trip and every
// way a file can be bad), fit_report.h (distances on a known case),
// write_surfaces.h (formats, colors, atomic writes).
#include <CGAL/Spherical_wavelet/internal/platform.h>
#include <CGAL/Spherical_wavelet/Icosahedral_hierarchy.h>
#include <CGAL/Spherical_wavelet/Multiresolution_model.h>
#include <CGAL/Spherical_wavelet/fit_geodesic_dome.h>
#include <CGAL/Spherical_wavelet/fit_report.h>
#include <CGAL/Spherical_wavelet/model_io.h>
#include <CGAL/Spherical_wavelet/parameters.h>
#include <CGAL/Spherical_wavelet/write_surfaces.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

namespace SW = CGAL::Spherical_wavelet;
namespace fs = std::filesystem;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Model = SW::Multiresolution_model<K>;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

/// A fresh empty directory per test, removed afterwards.
class Temp_dir {
public:
  /// `in_memory`: on /dev/shm when it exists (the corruption tests write
  /// thousands of small files; on a disk each truncate+discard costs milliseconds).
  explicit Temp_dir(bool in_memory = false) {
    static int n = 0;
    std::error_code ec;
    const fs::path base =
        in_memory && fs::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0 ? fs::path("/dev/shm")
                                                                                         : fs::temp_directory_path();
    path_ = base / ("sw_test_model_" + std::to_string(CGAL::Spherical_wavelet::internal::process_id()) + "_" + std::to_string(n++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Temp_dir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Names of the entries of the directory (to catch leftover temporaries).
  std::set<std::string> entries() const {
    std::set<std::string> s;
    for (auto& e : fs::directory_iterator(path_)) s.insert(e.path().filename().string());
    return s;
  }

private:
  fs::path path_;
};

std::vector<unsigned char> read_bytes(const std::string& f) {
  std::ifstream is(f, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
}
void write_bytes(const std::string& f, const std::vector<unsigned char>& b) {
  std::ofstream os(f, std::ios::binary | std::ios::trunc);
  os.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

/// A model of random data at level J with a color and a normal channel.
Model random_model(int J, const std::string& weighting, unsigned seed = 7, bool channels = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2, 2), c01(0, 1);
  const std::size_t n = SW::number_of_facets(J);
  std::vector<Point> nodes;
  std::map<std::string, std::vector<SW::Channel_value>> ch;
  for (std::size_t i = 0; i < n; ++i) nodes.emplace_back(u(rng), u(rng), u(rng));
  if (channels) {
    for (std::size_t i = 0; i < n; ++i) ch["color"].push_back({c01(rng), c01(rng), c01(rng)});
    for (std::size_t i = 0; i < n; ++i) ch["normal"].push_back({u(rng), u(rng), u(rng)});
  }
  Model m = SW::make_multiresolution_model(nodes, weighting, ch);
  m.center = {0.125, -0.5, 1.0 / 3.0};
  m.radius = 3.75;
  m.bbox = {-2, -2, -2, 2, 2, 2};
  m.input_points = 12345;
  return m;
}

void expect_bit_identical(const Model& a, const Model& b) {
  ASSERT_EQ(a.coarsest_level(), b.coarsest_level());
  ASSERT_EQ(a.finest_level(), b.finest_level());
  EXPECT_EQ(a.weighting(), b.weighting());
  EXPECT_EQ(a.input_points, b.input_points);
  EXPECT_EQ(0, std::memcmp(a.center.data(), b.center.data(), sizeof a.center));
  EXPECT_EQ(0, std::memcmp(&a.radius, &b.radius, sizeof a.radius));
  EXPECT_EQ(0, std::memcmp(a.bbox.data(), b.bbox.data(), sizeof a.bbox));
  ASSERT_EQ(a.geometry.size(), b.geometry.size());
  for (std::size_t i = 0; i < a.geometry.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double x = a.geometry.data()[i][c], y = b.geometry.data()[i][c];
      ASSERT_EQ(0, std::memcmp(&x, &y, sizeof x)) << "geometry " << i;
    }
  ASSERT_EQ(a.channels.size(), b.channels.size());
  for (const auto& [name, ch] : a.channels) {
    ASSERT_TRUE(b.channels.count(name)) << name;
    const auto& other = b.channels.at(name);
    ASSERT_EQ(ch.coarsest_level(), other.coarsest_level());
    ASSERT_EQ(ch.size(), other.size());
    EXPECT_EQ(0, std::memcmp(ch.data().data(), other.data().data(), ch.size() * sizeof(SW::Channel_value))) << name;
  }
}

/// Expects `read_model(file)` to throw Corrupt_file whose message contains `part`.
void expect_corrupt(const std::string& file, const std::string& part = "") {
  try {
    (void)SW::read_model<K>(file);
    ADD_FAILURE() << "no exception for " << file;
  } catch (const SW::Corrupt_file& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    if (!part.empty()) {
      EXPECT_NE(w.find(part), std::string::npos) << w;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

} // namespace

// ---------------------------------------------------------------- model_io

TEST(Model, ParallelTagGivesTheSameModelBitwise) {
  // make_multiresolution_model<Parallel_if_available_tag> from nodes and from a dome,
  // at a level large enough for the analysis to split its work, equals the sequential one.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  SW::Fitted_dome<K> dome;
  dome.level = 7;
  std::map<std::string, std::vector<SW::Channel_value>> ch;
  for (std::size_t i = 0; i < SW::number_of_facets(7); ++i) {
    dome.nodes.emplace_back(u(rng), u(rng), u(rng));
    ch["color"].push_back({u(rng), u(rng), u(rng)});
  }
  for (const char* w : {"uniform", "spherical"}) {
    const Model seq = SW::make_multiresolution_model(dome.nodes, w, ch);
    expect_bit_identical(seq, SW::make_multiresolution_model<CGAL::Parallel_if_available_tag>(dome.nodes, w, ch));
    const Model from_dome = SW::make_multiresolution_model<CGAL::Parallel_if_available_tag>(dome, w, ch);
    ASSERT_EQ(from_dome.geometry.size(), seq.geometry.size());
    EXPECT_EQ(0, std::memcmp(from_dome.geometry.data().data(), seq.geometry.data().data(),
                             seq.geometry.size() * sizeof(Point)))
        << w;
  }
}

TEST(ModelIo, Crc32CheckValue) {
  // The standard check value of CRC-32/ISO-HDLC (zlib.crc32(b"123456789")), also
  // when the bytes arrive in pieces as the buffered writer and reader feed them.
  EXPECT_EQ(SW::internal::model_io::crc32("123456789", 9), 0xCBF43926u);
  SW::internal::model_io::Crc32 a;
  a.process_bytes("1234", 4);
  a.process_bytes("56789", 5);
  EXPECT_EQ(a.checksum(), 0xCBF43926u);
}

TEST(ModelIo, RoundTripBitIdenticalEveryWeighting) {
  Temp_dir d;
  for (const char* w : {"uniform", "planar", "spherical", "exact"}) {
    const Model m = random_model(3, w);
    const std::string f = d.file(std::string(w) + ".swm");
    SW::write_model(f, m);
    std::optional<SW::Fit_report> rep;
    const Model r = SW::read_model<K>(f, &rep);
    expect_bit_identical(m, r);
    EXPECT_FALSE(rep.has_value());
    // The reconstruction from the read model is the same too.
    const auto a = m.level_points(3), b = r.level_points(3);
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]);
    // Same model, same bytes (deterministic writer).
    const std::string f2 = d.file(std::string(w) + "_again.swm");
    SW::write_model(f2, r);
    EXPECT_EQ(read_bytes(f), read_bytes(f2));
  }
  EXPECT_EQ(d.entries().size(), 8u); // no leftover temporaries
}

TEST(ModelIo, RoundTripLevel0NoChannelsAndCoarsestAboveZero) {
  Temp_dir d;
  const Model m0 = random_model(0, "uniform", 3, false);
  SW::write_model(d.file("l0.swm"), m0);
  expect_bit_identical(m0, SW::read_model<K>(d.file("l0.swm")));

  // Coefficients whose coarsest level is 2 (80 scaling coefficients).
  Model m = random_model(4, "spherical", 5);
  const auto fine = m.level_points(4);
  m.geometry = SW::analyze(fine, m.weights(), 2);
  for (auto& [name, ch] : m.channels) ch = SW::analyze(m.level_channel(name, 4), m.weights(), 2);
  SW::write_model(d.file("c2.swm"), m);
  const Model r = SW::read_model<K>(d.file("c2.swm"));
  EXPECT_EQ(r.coarsest_level(), 2);
  expect_bit_identical(m, r);
}

namespace {
/// A policy of one's own under a built-in name: not a built-in weighting.
struct Impostor_policy {
  static constexpr bool is_uniform = false;
  std::string name() const { return "spherical"; }
  std::vector<double> facet_areas(const SW::Icosahedral_hierarchy&, int level) const {
    return std::vector<double>(SW::number_of_facets(level), 1.0);
  }
};
/// A policy the model cannot name: its weights are "user".
struct Unnamed_policy {
  static constexpr bool is_uniform = false;
  std::string name() const { return "user"; }
  std::vector<double> facet_areas(const SW::Icosahedral_hierarchy&, int level) const {
    return std::vector<double>(SW::number_of_facets(level), 1.0);
  }
};
} // namespace

TEST(Model, PrecomputedWeightsGiveTheSameModelAndFileBitwise) {
  // the weights of a level never change: built once (from any hierarchy deep enough,
  // to that level or a finer one) and shared, they give the model the named weighting
  // gives, bit for bit, file bytes included
  Temp_dir d;
  const SW::Icosahedral_hierarchy h(4);
  for (const std::string w : {"uniform", "planar", "spherical", "exact"}) {
    for (int J : {0, 3}) {
      const Model a = random_model(J, w);
      const std::vector<Point> nodes = a.level_points(J);
      std::map<std::string, std::vector<SW::Channel_value>> ch;
      for (const auto& [name, c] : a.channels) ch[name] = a.level_channel(name, J);
      const Model named = SW::make_multiresolution_model(nodes, w, ch);
      for (int L : {J, 4}) {
        const auto weights = std::make_shared<const SW::Transform_weights>(SW::make_transform_weights(h, w, L));
        const Model b = SW::make_multiresolution_model(nodes, weights, ch);
        expect_bit_identical(named, b);
        EXPECT_EQ(&b.weights(), weights.get()) << "shared, not copied or rebuilt";
        const Model copy = b;
        EXPECT_EQ(&copy.weights(), weights.get());
        SW::write_model(d.file("named.swm"), named);
        SW::write_model(d.file("shared.swm"), b);
        EXPECT_EQ(read_bytes(d.file("named.swm")), read_bytes(d.file("shared.swm"))) << w << " J " << J << " L " << L;
        for (int j = 0; j <= J; ++j) {
          const auto p = named.level_points(j), q = b.level_points(j);
          ASSERT_EQ(0, std::memcmp(p.data(), q.data(), p.size() * sizeof(Point))) << w << " level " << j;
        }
        // the dome's factory takes either
        SW::Fitted_dome<K> dome;
        dome.level = J;
        dome.nodes = nodes;
        dome.center = Point(0.5, 0.25, -1);
        dome.radius = 2;
        dome.bbox = {-1, -2, -3, 1, 2, 3};
        dome.input_points = 99;
        const Model from_name = SW::make_multiresolution_model(dome, w, ch);
        const Model from_weights = SW::make_multiresolution_model(dome, weights, ch);
        expect_bit_identical(from_name, from_weights);
        EXPECT_EQ(from_weights.input_points, 99u);
        EXPECT_EQ(from_weights.radius, 2.0);
      }
    }
  }
}

TEST(Model, PrecomputedWeightsThatDoNotFitAreRefused) {
  const Model a = random_model(3, "spherical");
  const std::vector<Point> nodes = a.level_points(3);
  const SW::Icosahedral_hierarchy h(3);
  auto spherical2 = std::make_shared<const SW::Transform_weights>(SW::make_transform_weights(h, "spherical", 2));
  auto uniform2 = std::make_shared<const SW::Transform_weights>(2);
  EXPECT_THROW(SW::make_multiresolution_model(nodes, std::shared_ptr<const SW::Transform_weights>()),
               SW::Invalid_input);
  EXPECT_THROW(SW::make_multiresolution_model(nodes, spherical2), SW::Invalid_input); // to level 2 only
  EXPECT_THROW(SW::make_multiresolution_model(nodes, uniform2), SW::Invalid_input);
  const std::map<std::string, std::vector<SW::Channel_value>> short_channel{{"color", {{0, 0, 0}}}};
  auto spherical3 = std::make_shared<const SW::Transform_weights>(SW::make_transform_weights(h, "spherical"));
  EXPECT_THROW(SW::make_multiresolution_model(nodes, spherical3, short_channel), SW::Invalid_input);
  // set_weights: the model's own policy, covering its level
  Model m = a;
  EXPECT_THROW(m.set_weights(nullptr), SW::Invalid_input);
  EXPECT_THROW(m.set_weights(spherical2), SW::Invalid_input);
  EXPECT_THROW(m.set_weights(std::make_shared<const SW::Transform_weights>(3)), SW::Invalid_input); // "uniform"
  m.set_weights(spherical3);
  EXPECT_EQ(&m.weights(), spherical3.get());
  m.set_weighting("uniform"); // another built-in policy: its weights built on first use
  EXPECT_TRUE(m.weights().is_uniform());
  EXPECT_THROW(m.set_weighting("cubic"), SW::Invalid_input);
  EXPECT_THROW(m.set_weighting("user"), SW::Invalid_input);
  EXPECT_EQ(m.weighting(), "uniform");
}

TEST(Model, NodeChannelsTakeTheNearestPointsColorAndUnitNormal) {
  SW::Point_cloud<K> cloud;
  cloud.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  cloud.normals = {K::Vector_3(0, 0, 2), K::Vector_3(3, 4, 0), K::Vector_3(0, 0, 0)};
  cloud.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  SW::Fitted_dome<K> dome;
  dome.input_points = 3;
  dome.nearest = {2, 1, 1, 0};
  const auto ch = SW::node_channels(dome, cloud);
  ASSERT_EQ(ch.size(), 2u);
  const std::vector<SW::Channel_value> color{{0, 0, 1}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}};
  const std::vector<SW::Channel_value> normal{{0, 0, 0}, {0.6, 0.8, 0}, {0.6, 0.8, 0}, {0, 0, 1}};
  EXPECT_EQ(ch.at("color"), color);
  for (std::size_t k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(ch.at("normal")[k][c], normal[k][c], 1e-15) << k;
  cloud.colors.clear();
  EXPECT_EQ(SW::node_channels(dome, cloud).count("color"), 0u);
  cloud.normals.clear();
  EXPECT_TRUE(SW::node_channels(dome, cloud).empty());
  cloud.colors = {{1, 0, 0}, {0, 1, 0}}; // not the dome's cloud
  cloud.points.pop_back();
  EXPECT_THROW(SW::node_channels(dome, cloud), SW::Invalid_input);
}

TEST(Model, AUsersWeightingReachesTheModelButNotAFile) {
  // a Face_area_map: random positive weights on level 3, the model's own
  const SW::Icosahedral_hierarchy h(3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  std::vector<double> area(SW::number_of_facets(3));
  for (double& a : area) a = u(rng);
  const auto map = boost::make_iterator_property_map(area.begin(), boost::typed_identity_property_map<std::size_t>());
  const auto w = std::make_shared<const SW::Transform_weights>(h, SW::make_face_area_map(map, 3));
  const Model a = random_model(3, "spherical");
  const std::vector<Point> nodes = a.level_points(3);
  const Model m = SW::make_multiresolution_model(nodes, w);
  EXPECT_EQ(m.weighting(), "user");
  EXPECT_FALSE(m.has_built_in_weighting());
  EXPECT_EQ(&m.weights(), w.get());
  // its coefficients are those of that weighting (not of a built-in one), and it reconstructs
  const auto direct = SW::analyze(nodes, *w);
  for (std::size_t i = 0; i < direct.size(); ++i) EXPECT_EQ(m.geometry.data()[i], direct.data()[i]);
  const auto back = m.level_points(3);
  for (std::size_t i = 0; i < nodes.size(); ++i) EXPECT_NEAR(CGAL::squared_distance(back[i], nodes[i]), 0.0, 1e-24);
  EXPECT_NE(m.geometry.data()[1], a.geometry.data()[1]);
  const Model copy = m; // copies share the weights
  EXPECT_EQ(&copy.weights(), w.get());
  // a file holds built-in weightings only: refused with a message that says so, nothing written
  Temp_dir d;
  const std::string f = d.file("user.swm");
  try {
    SW::write_model(f, m);
    ADD_FAILURE() << "a user weighting was written";
  } catch (const SW::Invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("weights ('user') come from a policy of the caller's"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(f));
  // a policy of one's own named like a built-in one is not built in: a file would
  // name the wrong weights, so it is refused too, and a built-in model refuses its weights
  const auto impostor = std::make_shared<const SW::Transform_weights>(h, Impostor_policy());
  const Model mi = SW::make_multiresolution_model(nodes, impostor);
  EXPECT_EQ(mi.weighting(), "spherical");
  EXPECT_FALSE(mi.has_built_in_weighting());
  EXPECT_THROW(SW::write_model(f, mi), SW::Invalid_input);
  Model ms = SW::make_multiresolution_model(nodes, "spherical");
  EXPECT_TRUE(ms.has_built_in_weighting());
  EXPECT_THROW(ms.set_weights(impostor), SW::Invalid_input);
  EXPECT_TRUE(std::make_shared<const SW::Transform_weights>(h, SW::Spherical_area())->is_built_in());
  EXPECT_FALSE(w->is_built_in());
  // a user weighting with coefficients finer than its weights is an error, not a rebuild
  Model finer = m;
  finer.geometry = SW::Multiresolution_coefficients<Point>(0, 4);
  EXPECT_THROW(finer.weights(), SW::Invalid_input);
  // a model of a policy of one's own keeps its weights: neither a built-in policy's
  // nor another Face_area_map's (also named "user") replace them
  EXPECT_THROW(finer.set_weights(std::make_shared<const SW::Transform_weights>(h, SW::Spherical_area())),
               SW::Invalid_input);
  Model same = m;
  EXPECT_THROW(same.set_weights(std::make_shared<const SW::Transform_weights>(h, SW::make_face_area_map(map, 3))),
               SW::Invalid_input);
  same.set_weights(w); // its own weights again
  EXPECT_EQ(&same.weights(), w.get());
  // an impostor model does not take the genuine weights of the name it bears
  Model mi2 = mi;
  EXPECT_THROW(mi2.set_weights(std::make_shared<const SW::Transform_weights>(h, SW::Spherical_area())),
               SW::Invalid_input);
  EXPECT_FALSE(mi2.has_built_in_weighting());
  // Exact_spherical_area at another precision than a file's 128 bits is not built in
  EXPECT_FALSE(SW::Transform_weights(SW::Icosahedral_hierarchy(1), SW::Exact_spherical_area(256)).is_built_in());
  EXPECT_TRUE(SW::Transform_weights(SW::Icosahedral_hierarchy(1), SW::Exact_spherical_area()).is_built_in());
}

TEST(ModelIo, FitReportSectionRoundTrip) {
  Temp_dir d;
  const Model m = random_model(2, "spherical");
  SW::Fit_report rep;
  rep.number_of_points = 999;
  rep.bbox_diagonal = 6.928203230275509;
  for (int j = 0; j <= 2; ++j) {
    SW::Level_fit_error e;
    e.level = j;
    e.faces = SW::number_of_facets(j);
    e.mean = 0.1 / (j + 1);
    e.rms = 0.15 / (j + 1);
    e.p99 = 0.3 / (j + 1);
    e.max = 0.5 / (j + 1);
    e.set_relative(rep.bbox_diagonal);
    rep.levels.push_back(e);
  }
  SW::write_model(d.file("r.swm"), m, &rep);
  std::optional<SW::Fit_report> back;
  expect_bit_identical(m, SW::read_model<K>(d.file("r.swm"), &back));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->number_of_points, 999u);
  EXPECT_EQ(back->number_of_input_points, 999u); // not sampled: no extra section
  EXPECT_EQ(back->bbox_diagonal, rep.bbox_diagonal);
  ASSERT_EQ(back->levels.size(), 3u);
  for (int j = 0; j <= 2; ++j) {
    EXPECT_EQ(back->levels[j].level, j);
    EXPECT_EQ(back->levels[j].faces, SW::number_of_facets(j));
    EXPECT_EQ(back->levels[j].mean, rep.levels[j].mean);
    EXPECT_EQ(back->levels[j].rms, rep.levels[j].rms);
    EXPECT_EQ(back->levels[j].p99, rep.levels[j].p99);
    EXPECT_EQ(back->levels[j].max, rep.levels[j].max);
    EXPECT_EQ(back->levels[j].relative_max, rep.levels[j].relative_max);
  }
  // read without asking for the report still works
  expect_bit_identical(m, SW::read_model<K>(d.file("r.swm")));
}

TEST(ModelIo, UnknownSectionIsSkipped) {
  // A newer writer may add sections; this reader skips them (they are checksummed).
  Temp_dir d;
  const Model m = random_model(1, "planar");
  SW::write_model(d.file("m.swm"), m);
  std::vector<unsigned char> b = read_bytes(d.file("m.swm"));
  b.resize(b.size() - 8); // drop "0 sections" and the checksum
  auto put32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back((unsigned char)(v >> (8 * i)));
  };
  put32(1);
  for (char c : std::string("XTRA")) b.push_back((unsigned char)c);
  for (int i = 0; i < 8; ++i) b.push_back(i == 0 ? 3 : 0);
  b.insert(b.end(), {1, 2, 3});
  put32(SW::internal::model_io::crc32(b.data(), b.size()));
  write_bytes(d.file("x.swm"), b);
  expect_bit_identical(m, SW::read_model<K>(d.file("x.swm")));
}

TEST(ModelIo, NonFiniteCoefficientInAFileRejected) {
  // A file whose checksum is right but whose geometry or channel holds a NaN or an
  // infinity: read_model checks each value as it arrives and names it.
  Temp_dir d;
  const Model m = random_model(1, "uniform");
  SW::write_model(d.file("m.swm"), m);
  const std::vector<unsigned char> b = read_bytes(d.file("m.swm"));
  struct Case {
    double value;
    double bad;
    const char* what;
  };
  for (const Case& c : {Case{m.geometry.data()[7].y(), std::nan(""), "geometry coefficient 7 is not finite"},
                        Case{m.channels.at("color").data()[3][2], HUGE_VAL, "channel 'color' coefficient 3 is not finite"}}) {
    unsigned char pattern[8], bad[8];
    std::memcpy(pattern, &c.value, 8); // the file is little-endian, as this host
    std::memcpy(bad, &c.bad, 8);
    std::vector<unsigned char> x(b.begin(), b.end() - 4);
    const auto at = std::search(x.begin(), x.end(), std::begin(pattern), std::end(pattern));
    ASSERT_NE(at, x.end());
    std::copy(std::begin(bad), std::end(bad), at);
    const std::uint32_t crc = SW::internal::model_io::crc32(x.data(), x.size());
    for (int i = 0; i < 4; ++i) x.push_back((unsigned char)(crc >> (8 * i)));
    write_bytes(d.file("x.swm"), x);
    expect_corrupt(d.file("x.swm"), c.what);
  }
}

TEST(ModelIo, TruncatedFileRejectedAtEveryLength) {
  Temp_dir d(true);
  const Model m = random_model(2, "spherical");
  SW::Fit_report rep;
  rep.number_of_points = 10;
  rep.bbox_diagonal = 1;
  rep.levels.resize(3);
  SW::write_model(d.file("m.swm"), m, &rep);
  const std::vector<unsigned char> b = read_bytes(d.file("m.swm"));
  ASSERT_GT(b.size(), 20000u);
  // Every length in the header and the tail, a stride through the coefficients.
  std::vector<std::size_t> lengths;
  for (std::size_t n = 0; n < 300; ++n) lengths.push_back(n);
  for (std::size_t n = 300; n < b.size() - 300; n += 997) lengths.push_back(n);
  for (std::size_t n = b.size() - 300; n < b.size(); ++n) lengths.push_back(n);
  for (std::size_t n : lengths) {
    write_bytes(d.file("t.swm"), std::vector<unsigned char>(b.begin(), b.begin() + std::ptrdiff_t(n)));
    expect_corrupt(d.file("t.swm"), n < 8 ? "not a Spherical_wavelet model" : "");
  }
  write_bytes(d.file("t.swm"), std::vector<unsigned char>(b.begin(), b.begin() + 1000));
  expect_corrupt(d.file("t.swm"), "truncated");
}

TEST(ModelIo, EveryFlippedByteRejected) {
  Temp_dir d(true);
  const Model m = random_model(1, "exact");
  SW::Fit_report rep;
  rep.number_of_points = 10;
  rep.bbox_diagonal = 1;
  rep.levels.resize(2);
  SW::write_model(d.file("m.swm"), m, &rep);
  const std::vector<unsigned char> b = read_bytes(d.file("m.swm"));
  for (std::size_t i = 0; i < b.size(); ++i) {
    for (unsigned char mask : {0x01, 0x80}) {
      std::vector<unsigned char> c = b;
      c[i] ^= mask;
      write_bytes(d.file("f.swm"), c);
      expect_corrupt(d.file("f.swm"));
    }
  }
  // A flip in the coefficients is caught by the checksum, and said so.
  std::vector<unsigned char> c = b;
  c[b.size() / 2] ^= 0x10;
  write_bytes(d.file("f.swm"), c);
  expect_corrupt(d.file("f.swm"), "checksum mismatch");
}

TEST(ModelIo, WrongMagicVersionByteOrder) {
  Temp_dir d;
  SW::write_model(d.file("m.swm"), random_model(1, "uniform"));
  const std::vector<unsigned char> b = read_bytes(d.file("m.swm"));

  std::vector<unsigned char> c = b;
  c[1] = 'X';
  write_bytes(d.file("magic.swm"), c);
  expect_corrupt(d.file("magic.swm"), "not a Spherical_wavelet model file");

  c = b;
  c[8] = 2; // version 2
  write_bytes(d.file("v2.swm"), c);
  expect_corrupt(d.file("v2.swm"), "format version 2, this build reads version 1");

  c = b;
  c[12] = 1, c[13] = 2, c[14] = 3, c[15] = 4;
  write_bytes(d.file("be.swm"), c);
  expect_corrupt(d.file("be.swm"), "big-endian");

  write_bytes(d.file("text.swm"), std::vector<unsigned char>{'h', 'e', 'l', 'l', 'o', '\n'});
  expect_corrupt(d.file("text.swm"), "not a Spherical_wavelet model file");

  // A text-mode transfer (LF -> CRLF) breaks the magic itself.
  c = b;
  c.insert(c.begin() + 7, '\r');
  write_bytes(d.file("crlf.swm"), c);
  expect_corrupt(d.file("crlf.swm"), "not a Spherical_wavelet model file");
}

TEST(ModelIo, MissingOrUnreadableFile) {
  Temp_dir d;
  for (const std::string& f : {d.file("absent.swm"), d.file("")}) {
    try {
      (void)SW::read_model<K>(f);
      ADD_FAILURE() << "no exception";
    } catch (const SW::Corrupt_file& e) {
      ADD_FAILURE() << "missing file reported as corrupt: " << e.what();
    } catch (const SW::File_error& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("cannot"), std::string::npos) << w;
    }
  }
}

TEST(ModelIo, WriteRefusesBadModelsAndLeavesTargetUntouched) {
  Temp_dir d;
  const std::string f = d.file("m.swm");
  SW::write_model(f, random_model(1, "uniform"));
  const auto before = read_bytes(f);

  Model bad = random_model(1, "uniform", 9);
  bad = SW::make_multiresolution_model(bad.level_points(1), std::make_shared<const SW::Transform_weights>(
                                                                   SW::Icosahedral_hierarchy(1), Unnamed_policy()));
  EXPECT_THROW(SW::write_model(f, bad), SW::Invalid_input);
  bad = random_model(1, "uniform", 9);
  bad.geometry.data()[5] = Point(std::nan(""), 0, 0);
  EXPECT_THROW(SW::write_model(f, bad), SW::Invalid_input);
  bad = random_model(1, "uniform", 9);
  bad.channels["bad name"] = bad.channels["color"];
  EXPECT_THROW(SW::write_model(f, bad), SW::Invalid_input);
  bad = random_model(1, "uniform", 9);
  bad.channels["color"] = SW::Multiresolution_coefficients<SW::Channel_value>(0, 2);
  EXPECT_THROW(SW::write_model(f, bad), SW::Invalid_input);
  EXPECT_EQ(read_bytes(f), before);

  EXPECT_THROW(SW::write_model(d.file("no/such/dir/m.swm"), random_model(1, "uniform")), SW::File_error);
  // The target is a directory: the temp file is written, the rename fails, the temp is removed.
  fs::create_directory(d.file("dir.swm"));
  EXPECT_THROW(SW::write_model(d.file("dir.swm"), random_model(1, "uniform")), SW::File_error);
  EXPECT_EQ(d.entries(), (std::set<std::string>{"m.swm", "dir.swm"}));
}

// ---------------------------------------------------------------- fit_report

namespace {
/// The model of an exact sphere of radius R centerd at c: the nodes of level J
/// at the facet directions, scaled.
Model sphere_model(int J, double R, const Point& c, const std::string& weighting = "spherical") {
  SW::Icosahedral_hierarchy h(J);
  std::vector<Point> nodes;
  for (std::size_t k = 0; k < SW::number_of_facets(J); ++k) {
    const auto d = h.facet_direction(J, k);
    nodes.emplace_back(c.x() + R * d[0], c.y() + R * d[1], c.z() + R * d[2]);
  }
  return SW::make_multiresolution_model(nodes, weighting);
}

std::vector<Point> sphere_points(std::size_t n, double R, const Point& c, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Point> p;
  while (p.size() < n) {
    double x = g(rng), y = g(rng), z = g(rng), s = std::sqrt(x * x + y * y + z * z);
    if (s < 1e-9) continue;
    p.emplace_back(c.x() + R * x / s, c.y() + R * y / s, c.z() + R * z / s);
  }
  return p;
}
} // namespace

TEST(FitReport, SphereDistancesSmallAndDecreasing) {
  const double R = 2.5;
  const Point c(1, -2, 0.5);
  const Model m = sphere_model(5, R, c);
  const auto pts = sphere_points(20000, R, c);
  const SW::Fit_report r = SW::compute_fit_report(m, pts);
  EXPECT_EQ(r.number_of_points, pts.size());
  EXPECT_NEAR(r.bbox_diagonal, 2 * R * std::sqrt(3.0), 0.05 * R);
  ASSERT_EQ(r.levels.size(), 6u);
  for (int j = 0; j <= 5; ++j) {
    const auto& l = r.levels[j];
    EXPECT_EQ(l.level, j);
    EXPECT_EQ(l.faces, SW::number_of_facets(j));
    EXPECT_LE(l.mean, l.rms);
    EXPECT_LE(l.rms, l.max);
    EXPECT_LE(l.p99, l.max);
    EXPECT_GT(l.mean, 0);
    EXPECT_DOUBLE_EQ(l.relative_max, l.max / r.bbox_diagonal);
    if (j > 0) {
      // Chord error of a subdivided sphere falls about 4x a level.
      EXPECT_LT(l.mean, 0.4 * r.levels[j - 1].mean) << j;
      EXPECT_LT(l.max, 0.5 * r.levels[j - 1].max) << j;
    }
  }
  EXPECT_LT(r.levels[0].relative_max, 0.2);
  EXPECT_LT(r.levels[5].relative_max, 2e-3);

  // The same with one thread, and up to a level only.
  const SW::Fit_report one = SW::compute_fit_report(m, pts, SW::parameters::number_of_threads(1).level(3));
  ASSERT_EQ(one.levels.size(), 4u);
  for (int j = 0; j <= 3; ++j) {
    EXPECT_EQ(one.levels[j].mean, r.levels[j].mean);
    EXPECT_EQ(one.levels[j].p99, r.levels[j].p99);
    EXPECT_EQ(one.levels[j].max, r.levels[j].max);
  }
}

TEST(FitReport, LargeCloudsAreMeasuredOnAnEvenSample) {
  const double R = 1.0;
  const Point c(0, 0, 0);
  const Model m = sphere_model(4, R, c);
  const auto pts = sphere_points(30000, R, c);
  const SW::Fit_report all = SW::compute_fit_report(m, pts, SW::parameters::maximum_points(0));
  const SW::Fit_report some = SW::compute_fit_report(m, pts, SW::parameters::maximum_points(5000));
  EXPECT_EQ(all.number_of_points, 30000u);
  EXPECT_EQ(all.number_of_input_points, 30000u);
  EXPECT_EQ(some.number_of_points, 5000u);
  EXPECT_EQ(some.number_of_input_points, 30000u);
  EXPECT_EQ(some.bbox_diagonal, all.bbox_diagonal); // the whole cloud's
  for (int j = 0; j <= 4; ++j) {
    EXPECT_NEAR(some.levels[j].mean, all.levels[j].mean, 0.03 * all.levels[j].mean) << j;
    EXPECT_NEAR(some.levels[j].p99, all.levels[j].p99, 0.05 * all.levels[j].p99) << j;
    EXPECT_LE(some.levels[j].max, all.levels[j].max) << j;
  }
  // The table and the model file say that a sample was measured.
  std::ostringstream os;
  SW::print_fit_report(os, some);
  EXPECT_NE(os.str().find("a sample of 5000 of the 30000 input points"), std::string::npos) << os.str();
  Temp_dir d;
  SW::write_model(d.file("s.swm"), m, &some);
  std::optional<SW::Fit_report> back;
  SW::read_model<K>(d.file("s.swm"), &back);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->number_of_points, 5000u);
  EXPECT_EQ(back->number_of_input_points, 30000u);
  // Below the default size nothing is sampled.
  EXPECT_EQ(SW::compute_fit_report(m, pts).number_of_points, 30000u);
}

TEST(FitReport, PointsOnTheSurfaceHaveZeroDistance) {
  // The points are the vertices of level 3's closed surface itself.
  const Model m = sphere_model(3, 1, Point(0, 0, 0), "uniform");
  SW::Icosahedral_hierarchy h(3);
  const auto v = SW::surface_vertices_from_facet_values(h, 3, m.level_points(3));
  std::vector<Point> pts;
  for (const auto& p : v) pts.emplace_back(p[0], p[1], p[2]);
  const SW::Fit_report r = SW::compute_fit_report(m, pts);
  EXPECT_LT(r.levels[3].max, 1e-12);
  EXPECT_GT(r.levels[0].max, 1e-3);
  // The table prints one heading, one column line and a row per level.
  std::ostringstream os;
  SW::print_fit_report(os, r);
  const std::string t = os.str();
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 2 + 4);
  EXPECT_NE(t.find("p99/diag"), std::string::npos);
}

TEST(FitReport, SurfaceToCloudSeesASurfaceWithoutPoints) {
  // A sphere model against points on the whole sphere: near everywhere. Against
  // the upper half only (a region without samples, as a web is): the lower half
  // is far, up to the south pole, √2·R from the equator's points.
  const double R = 1.0;
  const Point c(0, 0, 0);
  const Model m = sphere_model(5, R, c);
  const auto all = sphere_points(20000, R, c);
  std::vector<Point> upper;
  for (const auto& p : all)
    if (p.z() >= 0) upper.push_back(p);
  const SW::Surface_to_cloud_distance whole = SW::compute_surface_to_cloud_distance(m, all);
  EXPECT_EQ(whole.level, 5);
  EXPECT_EQ(whole.faces, SW::number_of_facets(5));
  EXPECT_LT(whole.relative_max, 0.02); // random points: the widest gap is a few spacings
  EXPECT_EQ(whole.far_area_fraction, 0.0);
  EXPECT_LE(whole.mean, whole.p99);
  EXPECT_LE(whole.p99, whole.max);
  const SW::Surface_to_cloud_distance half = SW::compute_surface_to_cloud_distance(m, upper);
  EXPECT_NEAR(half.max, std::sqrt(2.0) * R, 0.03 * R);
  // the bbox of the upper half is 2R × 2R × R: diagonal 3R; far = beyond 0.06 R of the equator
  EXPECT_NEAR(half.far_distance, 0.06 * R, 0.002 * R);
  EXPECT_GT(half.far_area_fraction, 0.44);
  EXPECT_LT(half.far_area_fraction, 0.5);
  // the mean: half the area at 0, the lower half at 2R·sin(φ/2) from the equator
  // (φ below it, area ∝ cos φ): (1/2)·∫ 2 sin(φ/2) cos φ dφ over [0, π/2] = 0.276 R
  EXPECT_NEAR(half.mean, 0.276 * R, 0.015 * R);
  // an evenly sparse cloud is not "far": the threshold grows to 3 point spacings
  const auto sparse_pts = sphere_points(200, R, c);
  const auto sparse = SW::compute_surface_to_cloud_distance(m, sparse_pts);
  EXPECT_GT(sparse.relative_far_distance, 0.02);
  EXPECT_LT(sparse.far_area_fraction, 0.01);
  // one thread, a coarser level, the printed line
  const auto one = SW::compute_surface_to_cloud_distance(m, upper, SW::parameters::number_of_threads(1));
  EXPECT_EQ(one.mean, half.mean);
  EXPECT_EQ(one.p99, half.p99);
  EXPECT_EQ(SW::compute_surface_to_cloud_distance(m, upper, SW::parameters::level(2)).faces, SW::number_of_facets(2));
  std::ostringstream os;
  SW::print_surface_to_cloud_distance(os, half);
  EXPECT_NE(os.str().find("webs across gaps"), std::string::npos) << os.str();
  EXPECT_THROW(SW::compute_surface_to_cloud_distance(m, std::vector<Point>{}), SW::Invalid_input);
  EXPECT_THROW(SW::compute_surface_to_cloud_distance(m, std::vector<Point>{Point(0, std::nan(""), 0)}),
               SW::Invalid_input);
  EXPECT_THROW(SW::compute_surface_to_cloud_distance(m, all, SW::parameters::level(6)), SW::Invalid_input);
}

TEST(FitReport, BadInput) {
  const Model m = sphere_model(1, 1, Point(0, 0, 0));
  EXPECT_THROW(SW::compute_fit_report(m, std::vector<Point>{}), SW::Invalid_input);
  EXPECT_THROW(SW::compute_fit_report(m, std::vector<Point>{Point(std::nan(""), 0, 0)}), SW::Invalid_input);
  EXPECT_THROW(SW::compute_fit_report(m, std::vector<Point>{Point(0, 0, 0)}, SW::parameters::level(2)),
               SW::Invalid_input);
}

// ---------------------------------------------------------------- write_surfaces

TEST(WriteSurfaces, EveryFormatSurfaceAndDome) {
  Temp_dir d;
  const Model m = random_model(2, "spherical");
  SW::Icosahedral_hierarchy h(2);
  for (const char* ext : {"off", "ply", "obj", "OFF"}) {
    for (auto kind : {SW::Level_mesh_kind::surface, SW::Level_mesh_kind::dome}) {
      const bool dome = kind == SW::Level_mesh_kind::dome;
      const std::string f = d.file(std::string(dome ? "dome." : "surface.") + ext);
      SW::write_level_mesh(f, m, 2, h, SW::parameters::mesh_kind(kind));
      Mesh back;
      ASSERT_TRUE(CGAL::IO::read_polygon_mesh(f, back)) << f;
      EXPECT_EQ(num_faces(back), dome ? SW::number_of_vertices(2) : SW::number_of_facets(2)) << f;
      EXPECT_EQ(num_vertices(back), dome ? SW::number_of_facets(2) : SW::number_of_vertices(2)) << f;
      EXPECT_TRUE(CGAL::is_closed(back)) << f;
      // 17 significant digits (text) or binary doubles: positions exact.
      SW::Level_surface_mesh ref;
      SW::make_level_mesh(m, 2, h, ref, SW::parameters::mesh_kind(kind));
      auto it = vertices(back).begin();
      for (auto v : vertices(ref)) {
        ASSERT_EQ(back.point(*it), ref.point(v)) << f;
        ++it;
      }
    }
  }
  EXPECT_EQ(d.entries().size(), 8u) << "leftover temporary files"; // 4 extensions x (surface, dome)
}

TEST(WriteSurfaces, ColorsInOffAndPly) {
  Temp_dir d;
  Model m = random_model(1, "uniform");
  // A constant color gives the same color at every vertex, whatever the averaging.
  std::vector<SW::Channel_value> red(SW::number_of_facets(1), SW::Channel_value{1.0, 0.0, 0.5});
  m.channels["color"] = SW::analyze(red, m.weights());
  for (const char* ext : {"off", "ply"}) {
    const std::string f = d.file(std::string("c.") + ext);
    SW::write_level_mesh(f, m, 1);
    Mesh back;
    // Stream readers: the Surface_mesh overloads, which fill "v:color".
    std::ifstream is(f, std::ios::binary);
    ASSERT_TRUE(std::string(ext) == "off" ? CGAL::IO::read_OFF(is, back) : CGAL::IO::read_PLY(is, back)) << f;
    auto [cmap, found] = back.property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color");
    ASSERT_TRUE(found) << f;
    for (auto v : vertices(back)) {
      EXPECT_EQ(int(cmap[v].red()), 255);
      EXPECT_EQ(int(cmap[v].green()), 0);
      EXPECT_EQ(int(cmap[v].blue()), 128);
    }
  }
  // Without colors when asked.
  SW::write_level_mesh(d.file("n.off"), m, 1, SW::parameters::use_colors(false));
  Mesh back;
  std::ifstream is(d.file("n.off"));
  ASSERT_TRUE(CGAL::IO::read_OFF(is, back));
  EXPECT_FALSE((back.property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").second));
}

TEST(WriteSurfaces, UnknownExtensionAndFailuresLeaveNothing) {
  Temp_dir d;
  const Model m = random_model(1, "uniform");
  for (const char* name : {"x.stl", "x", "x.off.bak"}) {
    try {
      SW::write_level_mesh(d.file(name), m, 1);
      ADD_FAILURE() << name;
    } catch (const SW::File_error& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find(".off, .ply, .obj"), std::string::npos) << w;
    }
  }
  EXPECT_TRUE(d.entries().empty());

  // Failures leave the target as it was and no temporary behind.
  write_bytes(d.file("keep.off"), {'o', 'l', 'd'});
  EXPECT_THROW(SW::write_level_mesh(d.file("keep.off"), m, 7), SW::Invalid_input); // no such level
  EXPECT_EQ(read_bytes(d.file("keep.off")), (std::vector<unsigned char>{'o', 'l', 'd'}));
  fs::create_directory(d.file("isdir.off"));
  EXPECT_THROW(SW::write_level_mesh(d.file("isdir.off"), m, 1), SW::File_error); // rename onto a directory fails
  EXPECT_THROW(SW::write_level_mesh(d.file("missing/x.off"), m, 1), SW::File_error);
  EXPECT_EQ(d.entries(), (std::set<std::string>{"keep.off", "isdir.off"}));
}

TEST(WriteSurfaces, AllLevels) {
  Temp_dir d;
  const Model m = random_model(3, "spherical");
  const auto files = SW::write_all_levels(d.file("out/sub"), m, "ply");
  ASSERT_EQ(files.size(), 4u);
  for (int j = 0; j <= 3; ++j) {
    EXPECT_EQ(files[j], d.file("out/sub") + "/level_" + std::to_string(j) + ".ply");
    Mesh back;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(files[j], back));
    EXPECT_EQ(num_faces(back), SW::number_of_facets(j));
  }
  const auto domes =
      SW::write_all_levels(d.file("out/sub"), m, "off", SW::parameters::mesh_kind(SW::Level_mesh_kind::dome));
  EXPECT_EQ(domes.back(), d.file("out/sub") + "/dome_3.off");
  EXPECT_EQ(fs::directory_iterator(d.file("out/sub")) == fs::directory_iterator(), false);
  std::size_t n = 0;
  for (auto& e : fs::directory_iterator(d.file("out/sub"))) (void)e, ++n;
  EXPECT_EQ(n, 8u);
  EXPECT_THROW(SW::write_all_levels(d.file("out/sub"), m, "stl"), SW::File_error);
  write_bytes(d.file("plain"), {'x'});
  EXPECT_THROW(SW::write_all_levels(d.file("plain"), m), SW::File_error);
}
