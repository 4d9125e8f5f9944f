// The fuzz target of the model reader (issue 11): any bytes, read as a model file, must end in
// a model or in an InputError (one line, as the program prints it); a model that reads must
// build its structure and drop problem or fail with the errors a user is shown (ModelError,
// MechanismError, SolverError). Anything else, an uncaught exception, a crash, a sanitizer
// report or a message that is not one printable line, is a bug.
//
// Built two ways: with libFuzzer (scripts/fuzz.sh, clang -fsanitize=fuzzer,address), and with
// replay_main.cpp into `fuzz_replay`, which ctest runs over the corpus and every input the
// fuzzer ever found (tests/fuzz/corpus, tests/fuzz/found, the examples).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/drop/drop_problem.hpp"
#include "core/error.hpp"
#include "core/structure/structural_system.hpp"
#include "io/input_error.hpp"
#include "io/model_reader.hpp"

namespace {

// Inputs above this are cut: the reader's cost is linear, and the fuzzer learns nothing more.
constexpr std::size_t kMaxInput = 1 << 16;
// Models above this many nodes are read but not built (a built 10⁵-node model is a second).
constexpr std::size_t kMaxBuiltNodes = 400;

[[noreturn]] void bug(const char* what, const std::string& message) {
  std::fprintf(stderr, "fuzz target: %s: %s\n", what, message.c_str());
  std::abort();
}

void check_one_line(const std::string& message) {
  if (message.empty()) bug("empty error message", message);
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) bug("error message with a control character", message);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dropgrid;
  const std::string text(reinterpret_cast<const char*>(data), std::min(size, kMaxInput));
  try {
    LoadedModel loaded = read_model_text(text, "fuzz.yaml");
    if (loaded.model.nodes.size() > kMaxBuiltNodes) return 0;
    try {
      StructuralSystem system(loaded.model);
      DropProblem problem(system);
    } catch (const ModelError& e) {
      check_one_line(loaded.sources.format(e));
    } catch (const MechanismError& e) {
      check_one_line(loaded.sources.format(e));
    } catch (const SolverError& e) {
      check_one_line(e.what());
    }
  } catch (const InputError& e) {
    check_one_line(e.what());
  } catch (const std::exception& e) {
    bug("unexpected exception", e.what());
  }
  return 0;
}
