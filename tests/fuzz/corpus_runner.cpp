// Corpus replay without libFuzzer: feeds every file named on the command line (folders are
// read recursively, in sorted order) to the target's LLVMFuzzerTestOneInput, once each.
// Built in every test build so that ctest replays the seed corpus and the regression inputs
// (tests/fuzz/corpus/<target>/) under gcc, the release and the sanitizer builds alike.
// An invariant violation traps (AUVLOS_FUZZ_CHECK), which ctest reports as a failure.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::filesystem::path> inputsOf(const std::filesystem::path& arg) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(arg)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(arg)) {
      if (entry.is_regular_file()) {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(arg);
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t replayed = 0;
  for (int i = 1; i < argc; ++i) {
    const std::vector<std::filesystem::path> files = inputsOf(argv[i]);
    if (files.empty()) {
      std::fprintf(stderr, "corpus_runner: no input files in %s\n", argv[i]);
      return 2;
    }
    for (const std::filesystem::path& file : files) {
      std::ifstream stream(file, std::ios::binary);
      if (!stream) {
        std::fprintf(stderr, "corpus_runner: cannot read %s\n", file.string().c_str());
        return 2;
      }
      const std::vector<char> bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
      std::fprintf(stderr, "replay %s (%zu bytes)\n", file.string().c_str(), bytes.size());
      // Copy into an exactly sized buffer so that reads past the end are sanitizer reports.
      std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
      static const std::uint8_t kNoByte = 0;  // libFuzzer never passes a null pointer either
      LLVMFuzzerTestOneInput(data.empty() ? &kNoByte : data.data(), data.size());
      ++replayed;
    }
  }
  if (replayed == 0) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR_OR_FILE...\n", argv[0]);
    return 2;
  }
  std::printf("%zu inputs replayed, no invariant violated\n", replayed);
  return 0;
}
