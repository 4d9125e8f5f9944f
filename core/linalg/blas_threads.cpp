#include "core/linalg/blas_threads.hpp"

#include <dlfcn.h>

namespace dropgrid {
namespace {

using SetThreads = void (*)(int);
using GetThreads = int (*)();

struct OpenBlasControl {
  SetThreads set = nullptr;
  GetThreads get = nullptr;
  OpenBlasControl() {
    set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    if (!set || !get) set = nullptr;
  }
};

const OpenBlasControl& control() {
  static const OpenBlasControl c;  // looked up once; immutable afterwards
  return c;
}

}  // namespace

BlasThreadScope::BlasThreadScope(int threads) {
  const OpenBlasControl& c = control();
  if (!c.set) return;
  const int current = c.get();
  if (current == threads) return;
  previous_ = current;
  c.set(threads);
}

BlasThreadScope::~BlasThreadScope() {
  if (previous_ > 0) control().set(previous_);
}

}  // namespace dropgrid
