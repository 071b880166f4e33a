// SPDX-License-Identifier: GPL-3.0-or-later
// Replays inputs through a fuzz harness without libFuzzer: linked with one
// harness source, it feeds LLVMFuzzerTestOneInput every regular file of the
// directories (or the files) named on the command line, in name order; a
// missing directory holds no input, but there must be one input at least. A
// harness check aborts, an undocumented exception terminates, and an input
// slower than the limit fails the run: the corpus and every input that once
// crashed or hung a harness stay fixed on every build.
// Usage: replay [--max-seconds S] DIR|FILE...
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  double max_seconds = 10; // libFuzzer's -timeout of scripts/fuzz.sh
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--max-seconds" && i + 1 < argc) {
      max_seconds = std::atof(argv[++i]);
      continue;
    }
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(a))
        if (e.is_regular_file() && e.path().filename().string().front() != '.') files.push_back(e.path());
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (fs::is_regular_file(a, ec)) {
      inputs.push_back(a);
    } else {
      std::fprintf(stderr, "replay: no input in %s (missing)\n", a.c_str());
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "replay: no input at all\nusage: replay [--max-seconds S] DIR|FILE...\n");
    return 2;
  }
  int slow = 0;
  for (const auto& p : inputs) {
    std::ifstream is(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    if (!is.eof() && is.fail()) {
      std::fprintf(stderr, "replay: cannot read %s\n", p.c_str());
      return 1;
    }
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", p.c_str(), bytes.size());
    const auto t0 = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > max_seconds) {
      std::fprintf(stderr, "replay: %s took %.1f s (limit %.1f s)\n", p.c_str(), s, max_seconds);
      ++slow;
    }
  }
  std::printf("replay: %zu inputs, %d too slow\n", inputs.size(), slow);
  return slow ? 1 : 0;
}
