// Fuzz target: the navigation-log reader, parseNavLog(stream, "fuzz.csv").
//
// Input: the bytes of a navigation log (CSV).
//
// Contract under test (include/auvlos/sim/replay/navlog.hpp): the reader returns a NavLog or
// throws one NavLogError whose message names the origin first and stays on one line (every
// byte of the input quoted back is escaped). A returned log has at least one row, at most
// kMaxNavLogRows, and flags that agree with the columns found. Anything else escaping, a
// crash or a sanitizer report is a finding.
#include "fuzz_input.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>
#include <typeinfo>

#include "auvlos/sim/replay/navlog.hpp"

namespace {

constexpr const char* kOrigin = "fuzz.csv";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auvlos::sim::NavLog log = auvlos::sim::parseNavLog(in, kOrigin);
    AUVLOS_FUZZ_CHECK(!log.rows.empty());
    AUVLOS_FUZZ_CHECK(log.rows.size() <= auvlos::sim::kMaxNavLogRows);
    AUVLOS_FUZZ_CHECK(log.hasControlInputs() == log.missingControlInputs().empty());
  } catch (const auvlos::sim::NavLogError& e) {
    const std::string message = e.what();
    AUVLOS_FUZZ_CHECK(message.rfind(std::string(kOrigin) + ":", 0) == 0);  // names the file first
    AUVLOS_FUZZ_CHECK(message.find_first_of(std::string("\n\r\0", 3)) == std::string::npos);  // one line
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reader leaked %s: %s\n", typeid(e).name(), e.what());
    AUVLOS_FUZZ_FAIL("only NavLogError may escape the reader");
  } catch (...) {
    AUVLOS_FUZZ_FAIL("a non-standard exception escaped the reader");
  }
  return 0;
}
